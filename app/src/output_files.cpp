#include "thicket/app/output_files.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "thicket/framework/hdf5_output.hpp"

namespace thicket::app {

namespace fs = std::filesystem;

void check_writable_output(const std::string& target, std::string_view role, bool overwrite,
                           const std::vector<CommandInput>& inputs) {
  const auto same_file = [](const std::string& a, const std::string& b) {
    // The same file under another name (a link, ./x), or the same name for a file not made yet.
    std::error_code a_error;
    std::error_code b_error;
    if (fs::equivalent(a, b, a_error)) return true;
    const fs::path a_path = fs::weakly_canonical(a, a_error);
    const fs::path b_path = fs::weakly_canonical(b, b_error);
    return !a_error && !b_error && !a_path.empty() && a_path == b_path;
  };
  for (const CommandInput& input : inputs) {
    if (!input.path.empty() && same_file(target, input.path)) {
      throw std::runtime_error(std::string(role) + " file " + target + " is " + input.role + " (" + input.path +
                               ") of this command; choose another file");
    }
  }
  std::error_code error;
  if (!overwrite && fs::exists(fs::symlink_status(target, error))) {
    throw std::runtime_error(std::string(role) + " file " + target +
                             " exists; pass --overwrite or choose another file (nothing was written)");
  }
}

void write_file_whole(const std::string& path, std::string_view text) {
  const fs::path target(path);
  const fs::path fresh = staging_path(path);
  {
    std::ofstream file(fresh, std::ios::binary);
    file << text;
    file.close();
    if (!file) {
      std::error_code ignored;
      fs::remove(fresh, ignored);
      const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
      throw std::runtime_error("cannot write " + path +
                               (fs::is_directory(folder, ignored) ? " (the disk may be full, or the folder is not writable)"
                                                                 : " (no folder " + folder.string() + ")"));
    }
  }
  std::error_code error;
  fs::rename(fresh, target, error);
  if (error) {
    std::error_code ignored;
    fs::remove(fresh, ignored);
    throw std::runtime_error("cannot write " + path + ": " + error.message());
  }
}

}  // namespace thicket::app
