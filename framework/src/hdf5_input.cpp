#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "hdf5_handle.hpp"
#include "thicket/framework/hdf5_output.hpp"

namespace thicket {
namespace {

// "/final/position" or "final/position" -> {"final", "position"}; "/" -> {}.
std::vector<std::string> path_components(const std::string& path) {
  std::vector<std::string> components;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    if (end > start) {
      components.push_back(path.substr(start, end - start));
    }
    start = end + 1;
  }
  return components;
}

// The number of elements of `shape`; a damaged shape whose product overflows (and would
// size a buffer smaller than the dataspace HDF5 reads into it) is refused.
std::size_t element_count(const std::vector<std::size_t>& shape, const hdf5::Location& where) {
  std::size_t count = 1;
  for (const std::size_t extent : shape) {
    if (extent != 0 && count > std::numeric_limits<std::size_t>::max() / extent) {
      throw std::runtime_error(where.describe() + ": has a shape of more elements than memory can address");
    }
    count *= extent;
  }
  return count;
}

// The shape of a dataset's or attribute's dataspace; {} for a scalar.
std::vector<std::size_t> dataspace_shape(hid_t space, const hdf5::Location& where) {
  if (H5Sget_simple_extent_type(space) == H5S_NULL) {
    throw std::runtime_error(where.describe() + ": holds no data (null dataspace)");
  }
  const int rank = where.check(H5Sget_simple_extent_ndims(space), "cannot read the shape");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) {
    where.check(H5Sget_simple_extent_dims(space, dims.data(), nullptr), "cannot read the shape");
  }
  return {dims.begin(), dims.end()};
}

bool is_number(hid_t type) {
  const H5T_class_t kind = H5Tget_class(type);
  return kind == H5T_INTEGER || kind == H5T_FLOAT;
}

// Reads one string, variable or fixed length, from a dataset or an attribute: `read(memory
// type, buffer)` performs the H5Dread / H5Aread.
template <typename Read>
std::string read_string(hid_t stored_type, hid_t space, const hdf5::Location& where, Read read) {
  if (H5Tget_class(stored_type) != H5T_STRING) {
    throw std::runtime_error(where.describe() + ": is not text");
  }
  if (element_count(dataspace_shape(space, where), where) != 1) {
    throw std::runtime_error(where.describe() + ": holds more than one string");
  }
  const hdf5::DatatypeHandle memory_type(where.check(H5Tcopy(H5T_C_S1), "cannot make a string type"));
  where.check(H5Tset_cset(memory_type.get(), H5Tget_cset(stored_type)), "cannot make a string type");
  if (where.check(H5Tis_variable_str(stored_type), "cannot read the type") > 0) {
    where.check(H5Tset_size(memory_type.get(), H5T_VARIABLE), "cannot make a string type");
    char* text = nullptr;
    where.check(read(memory_type.get(), static_cast<void*>(&text)), "cannot read");
    std::string result = text != nullptr ? std::string(text) : std::string();
    // H5Treclaim replaces H5Dvlen_reclaim from 1.12 on (1.10 declares it but does not export it).
#if H5_VERSION_GE(1, 12, 0)
    (void)H5Treclaim(memory_type.get(), space, H5P_DEFAULT, &text);
#else
    (void)H5Dvlen_reclaim(memory_type.get(), space, H5P_DEFAULT, &text);
#endif
    return result;
  }
  // Fixed length: one byte more than stored, so the library can always terminate it
  // (it converts space- or NUL-padding to NUL termination).
  const std::size_t stored_size = H5Tget_size(stored_type);
  where.check(H5Tset_size(memory_type.get(), stored_size + 1), "cannot make a string type");
  where.check(H5Tset_strpad(memory_type.get(), H5T_STR_NULLTERM), "cannot make a string type");
  std::string buffer(stored_size + 1, '\0');
  where.check(read(memory_type.get(), static_cast<void*>(buffer.data())), "cannot read");
  return {buffer.c_str()};
}

}  // namespace

struct Hdf5Input::File {
  hdf5::FileHandle file;
};

Hdf5Input::Hdf5Input(const std::string& path) : path_(path), file_(std::make_unique<File>()) {
  hdf5::QuietErrors quiet;
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    throw std::runtime_error("cannot open " + path + ": no such file");
  }
  // HDF5's own message for a folder is its error stack (time, file descriptor, errno, buffer).
  if (std::filesystem::is_directory(path, error)) {
    throw std::runtime_error("cannot open " + path + ": a folder, not an HDF5 file");
  }
  file_->file = hdf5::FileHandle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (file_->file.get() < 0) {
    throw std::runtime_error("cannot open " + path + " as HDF5: " + hdf5::last_error_message());
  }
}

Hdf5Input::~Hdf5Input() {
  hdf5::QuietErrors quiet;
  file_.reset();
}

bool Hdf5Input::exists(const std::string& object_path) const {
  hdf5::QuietErrors quiet;
  const hdf5::Location where{path_, object_path};
  const hid_t file = file_->file.get();
  // H5Lexists fails (rather than answering false) when an intermediate group is missing, so
  // each level is checked in turn, and each intermediate level must be a group.
  std::string prefix;
  const std::vector<std::string> components = path_components(object_path);
  for (std::size_t level = 0; level < components.size(); ++level) {
    prefix += "/" + components[level];
    if (where.check(H5Lexists(file, prefix.c_str(), H5P_DEFAULT), "cannot look up") <= 0 ||
        where.check(H5Oexists_by_name(file, prefix.c_str(), H5P_DEFAULT), "cannot look up") <= 0) {
      return false;
    }
    if (level + 1 < components.size()) {
      const hdf5::ObjectHandle object(where.check(H5Oopen(file, prefix.c_str(), H5P_DEFAULT), "cannot open"));
      if (H5Iget_type(object.get()) != H5I_GROUP) {
        return false;
      }
    }
  }
  return true;
}

namespace {

// Opens dataset `name` of `file`, saying which of file and object is missing when one is.
hdf5::DatasetHandle open_dataset(const Hdf5Input& input, hid_t file, const hdf5::Location& where) {
  if (!input.exists(where.object)) {
    throw std::runtime_error(where.file + ": has no dataset " + where.object);
  }
  hdf5::QuietErrors quiet;
  return hdf5::DatasetHandle(
      where.check(H5Dopen2(file, where.object.c_str(), H5P_DEFAULT), "cannot open as a dataset"));
}

// Reads a numeric dataset into `values` converted to `memory_type`; returns its shape.
template <typename Value>
std::vector<std::size_t> read_numbers(hid_t dataset, hid_t memory_type, const hdf5::Location& where,
                                      std::vector<Value>& values) {
  const hdf5::DatatypeHandle type(where.check(H5Dget_type(dataset), "cannot read the type"));
  if (!is_number(type.get())) {
    throw std::runtime_error(where.describe() + ": does not hold numbers");
  }
  const hdf5::DataspaceHandle space(where.check(H5Dget_space(dataset), "cannot read the shape"));
  std::vector<std::size_t> shape = dataspace_shape(space.get(), where);
  const std::size_t count = element_count(shape, where);
  // A damaged shape (found by fuzz/fuzz_readers: 7.9e18 diameters in 32 bytes) would size the
  // buffer before libhdf5 notices; the data must fit the storage the file holds for it, allowing
  // for deflate (at most ~1032:1) and 1 MiB of fill values.
  const double stored_bytes = static_cast<double>(H5Dget_storage_size(dataset));
  const double needed_bytes = static_cast<double>(count) * static_cast<double>(H5Tget_size(type.get()));
  if (needed_bytes > 1032.0 * stored_bytes + 1048576.0) {
    throw std::runtime_error(where.describe() + ": a shape of " + std::to_string(count) + " values in " +
                             std::to_string(static_cast<std::uint64_t>(stored_bytes)) +
                             " bytes of storage (the file is damaged)");
  }
  values.resize(count);
  if (!values.empty()) {
    where.check(H5Dread(dataset, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
                "cannot read");
  }
  return shape;
}

}  // namespace

std::vector<double> Hdf5Input::read_reals(const std::string& dataset, std::vector<std::size_t>* shape) const {
  hdf5::QuietErrors quiet;
  const hdf5::Location where{path_, dataset};
  const hdf5::DatasetHandle handle = open_dataset(*this, file_->file.get(), where);
  std::vector<double> values;
  std::vector<std::size_t> found_shape = read_numbers(handle.get(), H5T_NATIVE_DOUBLE, where, values);
  if (shape != nullptr) {
    *shape = std::move(found_shape);
  }
  return values;
}

std::vector<std::int64_t> Hdf5Input::read_integers(const std::string& dataset,
                                                   std::vector<std::size_t>* shape) const {
  hdf5::QuietErrors quiet;
  const hdf5::Location where{path_, dataset};
  const hdf5::DatasetHandle handle = open_dataset(*this, file_->file.get(), where);
  const hdf5::DatatypeHandle type(where.check(H5Dget_type(handle.get()), "cannot read the type"));
  std::vector<std::int64_t> values;
  std::vector<std::size_t> found_shape;
  if (H5Tget_class(type.get()) == H5T_FLOAT) {
    // HDF5 would truncate 1.5 to 1 silently; a real that is not a whole number is an error.
    std::vector<double> reals;
    found_shape = read_numbers(handle.get(), H5T_NATIVE_DOUBLE, where, reals);
    constexpr double int64_limit = 9223372036854775808.0;  // 2^63
    values.reserve(reals.size());
    for (std::size_t index = 0; index < reals.size(); ++index) {
      const double real = reals[index];
      if (!(std::trunc(real) == real && real >= -int64_limit && real < int64_limit)) {
        throw std::runtime_error(where.describe() + ": value " + std::to_string(real) + " at index " +
                                 std::to_string(index) + " is not a whole number");
      }
      values.push_back(static_cast<std::int64_t>(real));
    }
  } else {
    found_shape = read_numbers(handle.get(), H5T_NATIVE_INT64, where, values);
  }
  if (shape != nullptr) {
    *shape = std::move(found_shape);
  }
  return values;
}

std::vector<Vec3> Hdf5Input::read_vectors(const std::string& dataset) const {
  std::vector<std::size_t> shape;
  const std::vector<double> values = read_reals(dataset, &shape);
  if (shape.size() != 2 || shape[1] != 3) {
    std::string found;
    for (const std::size_t extent : shape) {
      found += (found.empty() ? "" : " x ") + std::to_string(extent);
    }
    throw std::runtime_error(path_ + ": " + dataset + ": expected N x 3 vectors, found shape " +
                             (found.empty() ? std::string("scalar") : found));
  }
  std::vector<Vec3> vectors(shape[0]);
  for (std::size_t row = 0; row < vectors.size(); ++row) {
    vectors[row] = Vec3(values[3 * row], values[3 * row + 1], values[3 * row + 2]);
  }
  return vectors;
}

namespace {

// libhdf5 allocates (and fills) what a variable-length string's stored length says before it
// reads the string: up to 4 GiB, and seconds, for a damaged file (found by fuzz/fuzz_readers).
// In a contiguous dataset that length is the first 4 bytes, little-endian, of the raw data
// (HDF5 file format, "Variable-length data"), so it is checked against the file's size first.
void check_stored_text_length(hid_t dataset, hid_t type, const std::string& path, const hdf5::Location& where) {
  if (H5Tget_class(type) != H5T_STRING || H5Tis_variable_str(type) <= 0) return;
  const haddr_t offset = H5Dget_offset(dataset);
  if (offset == HADDR_UNDEF) return;
  std::ifstream file(path, std::ios::binary);
  std::array<unsigned char, 4> bytes{};
  file.seekg(static_cast<std::streamoff>(offset));
  file.read(reinterpret_cast<char*>(bytes.data()), bytes.size());
  std::error_code error;
  const std::uintmax_t file_size = std::filesystem::file_size(path, error);
  if (!file || error) return;  // libhdf5 reports what it cannot read
  const std::uint32_t length = bytes[0] | (std::uint32_t{bytes[1]} << 8) | (std::uint32_t{bytes[2]} << 16) |
                               (std::uint32_t{bytes[3]} << 24);
  if (length > file_size) {
    throw std::runtime_error(where.describe() + ": a text of " + std::to_string(length) + " bytes in a file of " +
                             std::to_string(file_size) + " (the file is damaged)");
  }
}

}  // namespace

std::string Hdf5Input::read_text(const std::string& dataset) const {
  hdf5::QuietErrors quiet;
  const hdf5::Location where{path_, dataset};
  const hdf5::DatasetHandle handle = open_dataset(*this, file_->file.get(), where);
  const hdf5::DatatypeHandle type(where.check(H5Dget_type(handle.get()), "cannot read the type"));
  check_stored_text_length(handle.get(), type.get(), path_, where);
  const hdf5::DataspaceHandle space(where.check(H5Dget_space(handle.get()), "cannot read the shape"));
  return read_string(type.get(), space.get(), where, [&](hid_t memory_type, void* buffer) {
    return H5Dread(handle.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  });
}

namespace {

hdf5::AttributeHandle open_attribute(const Hdf5Input& input, hid_t file, const std::string& object_path,
                                     const std::string& name, const hdf5::Location& where) {
  if (!input.exists(object_path)) {
    throw std::runtime_error(where.file + ": has no object " + object_path);
  }
  hdf5::QuietErrors quiet;
  const std::string path = object_path.empty() ? std::string("/") : object_path;
  if (where.check(H5Aexists_by_name(file, path.c_str(), name.c_str(), H5P_DEFAULT), "cannot look up") <= 0) {
    throw std::runtime_error(where.describe() + ": no such attribute");
  }
  return hdf5::AttributeHandle(where.check(
      H5Aopen_by_name(file, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), "cannot open"));
}

}  // namespace

std::string Hdf5Input::attribute_text(const std::string& object_path, const std::string& name) const {
  hdf5::QuietErrors quiet;
  const hdf5::Location where{path_, object_path + " attribute " + name};
  const hdf5::AttributeHandle attribute = open_attribute(*this, file_->file.get(), object_path, name, where);
  const hdf5::DatatypeHandle type(where.check(H5Aget_type(attribute.get()), "cannot read the type"));
  const hdf5::DataspaceHandle space(where.check(H5Aget_space(attribute.get()), "cannot read the shape"));
  return read_string(type.get(), space.get(), where, [&](hid_t memory_type, void* buffer) {
    return H5Aread(attribute.get(), memory_type, buffer);
  });
}

double Hdf5Input::attribute_real(const std::string& object_path, const std::string& name) const {
  hdf5::QuietErrors quiet;
  const hdf5::Location where{path_, object_path + " attribute " + name};
  const hdf5::AttributeHandle attribute = open_attribute(*this, file_->file.get(), object_path, name, where);
  const hdf5::DatatypeHandle type(where.check(H5Aget_type(attribute.get()), "cannot read the type"));
  const hdf5::DataspaceHandle space(where.check(H5Aget_space(attribute.get()), "cannot read the shape"));
  if (!is_number(type.get())) {
    throw std::runtime_error(where.describe() + ": is not a number");
  }
  if (element_count(dataspace_shape(space.get(), where), where) != 1) {
    throw std::runtime_error(where.describe() + ": holds more than one number");
  }
  double value = 0.0;
  where.check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), "cannot read");
  return value;
}

std::vector<std::string> Hdf5Input::child_groups(const std::string& group_path) const {
  hdf5::QuietErrors quiet;
  const hdf5::Location where{path_, group_path};
  if (!exists(group_path)) throw std::runtime_error(path_ + ": has no group " + group_path);
  const hdf5::GroupHandle group(where.check(H5Gopen2(file_->file.get(), group_path.c_str(), H5P_DEFAULT),
                                            "cannot open as a group"));
  struct Found {
    std::vector<std::string> names;
  } found;
  const auto visit = [](hid_t parent, const char* name, const H5L_info_t* /*info*/, void* data) -> herr_t {
    H5O_info_t object;
    if (H5Oget_info_by_name2(parent, name, &object, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return -1;
    if (object.type == H5O_TYPE_GROUP) static_cast<Found*>(data)->names.emplace_back(name);
    return 0;
  };
  hsize_t index = 0;
  where.check(H5Literate(group.get(), H5_INDEX_NAME, H5_ITER_INC, &index, visit, &found), "cannot list");
  return found.names;
}

}  // namespace thicket
