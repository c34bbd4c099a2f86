#pragma once
// Safe use of the HDF5 C API for hdf5_output.cpp and hdf5_input.cpp (private to the framework):
// identifiers owned by RAII handles, and failures turned into exceptions that name the file and
// the object instead of HDF5's error-stack dump on stderr.
#include <hdf5.h>

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace thicket::hdf5 {

// Owns one HDF5 identifier and closes it with the H5?close that matches its kind.
template <herr_t (*Close)(hid_t)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  [[nodiscard]] hid_t get() const { return id_; }
  // Gives up ownership (the caller closes the identifier, and can see the close fail).
  hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }
  void reset() {
    if (id_ >= 0) {
      // A failed close cannot be reported from a destructor; the data were flushed before.
      (void)Close(id_);
      id_ = H5I_INVALID_HID;
    }
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
};

using FileHandle = Handle<H5Fclose>;
using GroupHandle = Handle<H5Gclose>;
using DatasetHandle = Handle<H5Dclose>;
using DataspaceHandle = Handle<H5Sclose>;
using DatatypeHandle = Handle<H5Tclose>;
using AttributeHandle = Handle<H5Aclose>;
using PropertyListHandle = Handle<H5Pclose>;
using ObjectHandle = Handle<H5Oclose>;

// Silences HDF5's automatic error printing while in scope and restores the previous handler
// afterwards, so the library's global setting is left as found. (In a thread-safe HDF5 build
// the setting is per thread, which is why every entry point sets it rather than once per file.)
class QuietErrors {
 public:
  QuietErrors() {
    (void)H5Eget_auto2(H5E_DEFAULT, &previous_function_, &previous_data_);
    (void)H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietErrors() { (void)H5Eset_auto2(H5E_DEFAULT, previous_function_, previous_data_); }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t previous_function_ = nullptr;
  void* previous_data_ = nullptr;
};

// The most specific message on HDF5's error stack of this thread (e.g. "file signature not
// found"), which is what tells a user why the call failed.
inline std::string last_error_message() {
  std::string message;
  auto take_innermost = [](unsigned position, const H5E_error2_t* error, void* out) -> herr_t {
    if (position == 0 && error->desc != nullptr) {
      *static_cast<std::string*>(out) = error->desc;
    }
    return 0;
  };
  (void)H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, take_innermost, &message);
  if (message.empty()) return "unknown HDF5 error";
  // A failed system call comes as "file write failed: time = ..., filename = ..., errno = 28,
  // error message = 'No space left on device', buf = ...": the system's message is what says why.
  const std::string_view marker = "error message = '";
  const std::size_t at = message.find(marker);
  if (at != std::string::npos) {
    const std::size_t start = at + marker.size();
    const std::size_t end = message.find('\'', start);
    const std::size_t head = message.find(':');
    if (end != std::string::npos) {
      return (head != std::string::npos && head < at ? message.substr(0, head) + ": " : std::string()) +
             message.substr(start, end - start);
    }
  }
  return message;
}

// Where a failure happened, for messages of the form "FILE: /OBJECT: cannot ...: why".
struct Location {
  std::string file;
  std::string object;

  [[nodiscard]] std::string describe() const { return file + ": " + object; }
  [[noreturn]] void fail(std::string_view what) const {
    throw std::runtime_error(describe() + ": " + std::string(what) + ": " + last_error_message());
  }
  // Returns `status` (an identifier or herr_t) if it does not signal failure, else throws.
  template <typename Status>
  Status check(Status status, std::string_view what) const {
    if (status < 0) {
      fail(what);
    }
    return status;
  }
};

// "/a" + "b" -> "/a/b"; "/" + "b" -> "/b".
inline std::string child_path(const std::string& parent, std::string_view name) {
  std::string path = parent;
  if (path.empty() || path.back() != '/') {
    path += '/';
  }
  path += name;
  return path;
}

// A variable-length UTF-8 string type: what h5py reads back as `str`.
inline DatatypeHandle utf8_string_type(const Location& where) {
  DatatypeHandle type(where.check(H5Tcopy(H5T_C_S1), "cannot make a string type"));
  where.check(H5Tset_size(type.get(), H5T_VARIABLE), "cannot make a string type");
  where.check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "cannot make a string type");
  return type;
}

}  // namespace thicket::hdf5
