#pragma once
// What the fuzz targets share: the verdict on an exception, and the input as a file.
//
// A reader may refuse an input only with an exception that carries a message for the user: a
// std::runtime_error (ConfigError, DataError and yaml-cpp's exceptions are ones) whose what()
// is not empty. Anything else escaping (std::logic_error and its kin, which mean a check let
// the input through to code that assumed it valid; bad_alloc; a non-standard exception) is a
// finding: the target aborts, and libFuzzer keeps the input as a crash.
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <typeinfo>

namespace thicket::fuzz {

[[noreturn]] inline void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "thicket fuzz: %s: %s\n", what, detail.c_str());
  std::abort();
}

// Runs `body`; a refusal with a message is fine, anything else aborts.
template <typename Body>
void expect_refusal_at_most(Body&& body) {
  try {
    body();
  } catch (const std::logic_error& error) {
    finding("std::logic_error escaped (an input got past the checks)", std::string(typeid(error).name()) + ": " + error.what());
  } catch (const std::runtime_error& error) {
    if (std::string_view(error.what()).empty()) finding("a runtime_error without a message", typeid(error).name());
  } catch (const std::exception& error) {
    finding("an unexpected exception", std::string(typeid(error).name()) + ": " + error.what());
  } catch (...) {
    finding("a non-standard exception", "(...)");
  }
}

// The input as a file that exists only in memory (memfd): nothing is created on disk; its
// path is /proc/self/fd/N.
class MemoryFile {
 public:
  MemoryFile(const std::uint8_t* data, std::size_t size) : fd_(memfd_create("thicket-fuzz", MFD_CLOEXEC)) {
    if (fd_ < 0) finding("memfd_create failed", std::to_string(errno));
    std::size_t written = 0;
    while (written < size) {
      const ssize_t n = ::write(fd_, data + written, size - written);
      if (n <= 0) finding("writing the memfd failed", std::to_string(errno));
      written += static_cast<std::size_t>(n);
    }
  }
  ~MemoryFile() { ::close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;
  [[nodiscard]] std::string path() const { return "/proc/self/fd/" + std::to_string(fd_); }

 private:
  int fd_;
};

// A private folder under TMPDIR for the readers that need a real file with a name (HDF5, a
// sweep index and the summaries beside it); removed when the process exits.
class ScratchFolder {
 public:
  ScratchFolder() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/thicket-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) finding("mkdtemp failed", pattern);
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

  // Writes `size` bytes to the file `name` in the folder (replacing it) and returns its path.
  [[nodiscard]] std::string write(const std::string& name, const std::uint8_t* data, std::size_t size) const {
    const std::string file = (path_ / name).string();
    const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) finding("cannot write a scratch file", file);
    std::size_t written = 0;
    while (written < size) {
      const ssize_t n = ::write(fd, data + written, size - written);
      if (n <= 0) finding("writing a scratch file failed", file);
      written += static_cast<std::size_t>(n);
    }
    ::close(fd);
    return file;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace thicket::fuzz
