#include "thicket/framework/hdf5_output.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>
#include <system_error>

#include "hdf5_handle.hpp"

namespace thicket {
namespace {

// Rows per chunk of an extendable series: one chunk holds 256 observations, small enough that
// a short run's file stays small and large enough that a long run's index stays shallow. Wide
// rows (histograms of many bins) get fewer rows so that a chunk stays within ~1 MiB, the
// default chunk cache of one dataset.
constexpr hsize_t series_chunk_rows = 256;
constexpr hsize_t max_chunk_values = (hsize_t{1} << 20) / sizeof(double);

hsize_t chunk_rows_for(hsize_t width) {
  return std::clamp<hsize_t>(max_chunk_values / std::max<hsize_t>(width, 1), 1, series_chunk_rows);
}

// A Sink over one HDF5 group. It owns its child groups (so the references group() hands out
// stay valid as long as it does) and keeps the series it appends to open between appends.
class GroupSink final : public Sink {
 public:
  GroupSink(std::string file_path, hdf5::GroupHandle group, std::string object_path)
      : file_path_(std::move(file_path)), group_(std::move(group)), path_(std::move(object_path)) {}

  void append(std::string_view series, double value) override {
    hdf5::QuietErrors quiet;
    append_one_row(open_series(series, 0), &value);
  }

  void append_row(std::string_view series, std::span<const double> row) override {
    hdf5::QuietErrors quiet;
    if (row.empty()) {
      throw std::invalid_argument(at(series).describe() + ": a row must have at least one value");
    }
    append_one_row(open_series(series, row.size()), row.data());
  }

  void write(std::string_view dataset, std::span<const double> values,
             std::vector<std::size_t> shape) override {
    hdf5::QuietErrors quiet;
    write_array(dataset, values.data(), values.size(), shape, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
  }

  void write(std::string_view dataset, std::span<const std::int64_t> values,
             std::vector<std::size_t> shape) override {
    hdf5::QuietErrors quiet;
    write_array(dataset, values.data(), values.size(), shape, H5T_STD_I64LE, H5T_NATIVE_INT64);
  }

  void write_text(std::string_view dataset, std::string_view text) override {
    hdf5::QuietErrors quiet;
    const hdf5::Location where = at(dataset);
    remove_dataset(dataset, where);
    const hdf5::DatatypeHandle type = hdf5::utf8_string_type(where);
    const hdf5::DataspaceHandle space(where.check(H5Screate(H5S_SCALAR), "cannot make a dataspace"));
    const std::string name(dataset);
    const hdf5::DatasetHandle created(where.check(
        H5Dcreate2(group_.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                   H5P_DEFAULT),
        "cannot create text dataset"));
    const std::string copy(text);  // NUL-terminated for the variable-length string
    const char* pointer = copy.c_str();
    where.check(H5Dwrite(created.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer),
                "cannot write text");
  }

  void set_attribute(std::string_view name, double value) override {
    hdf5::QuietErrors quiet;
    write_attribute(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
  }

  void set_attribute(std::string_view name, std::int64_t value) override {
    hdf5::QuietErrors quiet;
    write_attribute(name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
  }

  void set_attribute(std::string_view name, std::string_view value) override {
    hdf5::QuietErrors quiet;
    const hdf5::DatatypeHandle type = hdf5::utf8_string_type(attribute_location(name));
    const std::string copy(value);
    const char* pointer = copy.c_str();
    write_attribute(name, type.get(), type.get(), &pointer);
  }

  Sink& group(std::string_view name) override {
    hdf5::QuietErrors quiet;
    if (auto found = children_.find(name); found != children_.end()) {
      return *found->second;
    }
    const hdf5::Location where = at(name);
    const std::string key(name);
    const htri_t exists = where.check(H5Lexists(group_.get(), key.c_str(), H5P_DEFAULT),
                                      "cannot look up group");
    hdf5::GroupHandle child(
        exists > 0 ? where.check(H5Gopen2(group_.get(), key.c_str(), H5P_DEFAULT), "cannot open group")
                   : where.check(H5Gcreate2(group_.get(), key.c_str(), H5P_DEFAULT, H5P_DEFAULT,
                                            H5P_DEFAULT),
                                 "cannot create group"));
    auto sink = std::make_unique<GroupSink>(file_path_, std::move(child), where.object);
    return *children_.emplace(key, std::move(sink)).first->second;
  }

  void flush() override {
    hdf5::QuietErrors quiet;
    // Any identifier in the file names the file; GLOBAL also flushes files mounted on it.
    hdf5::Location{file_path_, path_}.check(H5Fflush(group_.get(), H5F_SCOPE_GLOBAL),
                                            "cannot flush");
  }

 private:
  // An extendable dataset this sink appends to; width 0 marks a 1-D series.
  struct Series {
    hdf5::DatasetHandle dataset;
    hdf5::Location where;
    hsize_t width = 0;
    hsize_t rows = 0;
  };

  // The location of child `name`, after checking it is one path component.
  [[nodiscard]] hdf5::Location at(std::string_view name) const {
    if (name.empty() || name == "." || name.find('/') != std::string_view::npos) {
      throw std::invalid_argument(file_path_ + ": " + path_ + ": '" + std::string(name) +
                                  "' is not a valid name (one path component, no '/')");
    }
    return hdf5::Location{file_path_, hdf5::child_path(path_, name)};
  }

  [[nodiscard]] hdf5::Location attribute_location(std::string_view name) const {
    if (name.empty()) {
      throw std::invalid_argument(file_path_ + ": " + path_ + ": an attribute needs a name");
    }
    return hdf5::Location{file_path_, path_ + " attribute " + std::string(name)};
  }

  [[nodiscard]] bool link_exists(const std::string& name, const hdf5::Location& where) const {
    return where.check(H5Lexists(group_.get(), name.c_str(), H5P_DEFAULT), "cannot look up") > 0;
  }

  // H5I_GROUP, H5I_DATASET or H5I_DATATYPE (a committed type) for an existing link.
  [[nodiscard]] H5I_type_t object_type(const std::string& name, const hdf5::Location& where) const {
    const hdf5::ObjectHandle object(
        where.check(H5Oopen(group_.get(), name.c_str(), H5P_DEFAULT), "cannot open"));
    return H5Iget_type(object.get());
  }

  // Unlinks dataset `name` if present, so it can be written anew. (HDF5 does not reuse the
  // space of an unlinked dataset; replacements of changing shape therefore grow the file.)
  void remove_dataset(std::string_view name, const hdf5::Location& where) {
    const std::string key(name);
    if (!link_exists(key, where)) {
      return;
    }
    if (object_type(key, where) != H5I_DATASET) {
      throw std::runtime_error(where.describe() + ": is a group, not a dataset; cannot replace it");
    }
    if (auto open = series_.find(name); open != series_.end()) {
      series_.erase(open);
    }
    where.check(H5Ldelete(group_.get(), key.c_str(), H5P_DEFAULT), "cannot replace dataset");
  }

  // The series `name` of rows of `width` values (0: a 1-D series of single values), opened or
  // created on first use.
  Series& open_series(std::string_view name, std::size_t width) {
    const hsize_t wanted_width = width;
    auto found = series_.find(name);
    if (found == series_.end()) {
      const hdf5::Location where = at(name);
      const std::string key(name);
      Series series = link_exists(key, where) ? reopen_series(key, where) : create_series(key, wanted_width, where);
      found = series_.emplace(key, std::move(series)).first;
    }
    Series& series = found->second;
    if (series.width != wanted_width) {
      const auto shape = [](hsize_t w) {
        return w == 0 ? std::string("single values") : "rows of width " + std::to_string(w);
      };
      throw std::invalid_argument(at(name).describe() + ": series holds " + shape(series.width) +
                                  ", got " + shape(wanted_width));
    }
    return series;
  }

  Series create_series(const std::string& name, hsize_t width, const hdf5::Location& where) {
    const int rank = width == 0 ? 1 : 2;
    const hsize_t dims[2] = {0, width};
    const hsize_t max_dims[2] = {H5S_UNLIMITED, width};
    const hsize_t chunk[2] = {chunk_rows_for(width), width};
    const hdf5::DataspaceHandle space(
        where.check(H5Screate_simple(rank, dims, max_dims), "cannot make a dataspace"));
    const hdf5::PropertyListHandle properties(
        where.check(H5Pcreate(H5P_DATASET_CREATE), "cannot make dataset properties"));
    where.check(H5Pset_chunk(properties.get(), rank, chunk), "cannot set the chunk size");
    Series series;
    series.dataset = hdf5::DatasetHandle(where.check(
        H5Dcreate2(group_.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                   properties.get(), H5P_DEFAULT),
        "cannot create series"));
    series.where = where;
    series.width = width;
    return series;
  }

  // A dataset of that name already in the group: appending continues it if it is an
  // extendable real series; anything else is a mistake of the caller.
  Series reopen_series(const std::string& name, const hdf5::Location& where) {
    if (object_type(name, where) != H5I_DATASET) {
      throw std::runtime_error(where.describe() + ": is a group, not a series");
    }
    Series series;
    series.dataset = hdf5::DatasetHandle(
        where.check(H5Dopen2(group_.get(), name.c_str(), H5P_DEFAULT), "cannot open series"));
    const hdf5::DataspaceHandle space(
        where.check(H5Dget_space(series.dataset.get()), "cannot read the shape"));
    const int rank = where.check(H5Sget_simple_extent_ndims(space.get()), "cannot read the shape");
    hsize_t dims[2] = {0, 0};
    hsize_t max_dims[2] = {0, 0};
    if (rank == 1 || rank == 2) {
      where.check(H5Sget_simple_extent_dims(space.get(), dims, max_dims), "cannot read the shape");
    }
    const hdf5::DatatypeHandle type(where.check(H5Dget_type(series.dataset.get()), "cannot read the type"));
    if ((rank != 1 && rank != 2) || max_dims[0] != H5S_UNLIMITED ||
        H5Tget_class(type.get()) != H5T_FLOAT) {
      throw std::runtime_error(where.describe() + ": exists and is not an extendable real series");
    }
    series.where = where;
    series.rows = dims[0];
    series.width = rank == 1 ? 0 : dims[1];
    return series;
  }

  void append_one_row(Series& series, const double* row) {
    const hdf5::Location& where = series.where;
    const int rank = series.width == 0 ? 1 : 2;
    const hsize_t width = std::max<hsize_t>(series.width, 1);
    const hsize_t new_dims[2] = {series.rows + 1, width};
    where.check(H5Dset_extent(series.dataset.get(), new_dims), "cannot extend series");
    const hdf5::DataspaceHandle file_space(
        where.check(H5Dget_space(series.dataset.get()), "cannot read the shape"));
    const hsize_t start[2] = {series.rows, 0};
    const hsize_t count[2] = {1, width};
    where.check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
                "cannot select the new row");
    const hdf5::DataspaceHandle memory_space(
        where.check(H5Screate_simple(rank, count, nullptr), "cannot make a dataspace"));
    where.check(H5Dwrite(series.dataset.get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                         H5P_DEFAULT, row),
                "cannot append to series");
    ++series.rows;
  }

  void write_array(std::string_view name, const void* values, std::size_t size,
                   const std::vector<std::size_t>& shape, hid_t file_type, hid_t memory_type) {
    const hdf5::Location where = at(name);
    std::size_t expected = 1;
    for (const std::size_t extent : shape) {
      expected *= extent;
    }
    if (expected != size) {
      throw std::invalid_argument(where.describe() + ": the shape holds " + std::to_string(expected) +
                                  " values, got " + std::to_string(size));
    }
    const std::vector<hsize_t> dims(shape.begin(), shape.end());
    const std::string key(name);
    hdf5::DatasetHandle dataset = reusable_dataset(key, dims, file_type, where);
    if (dataset.get() < 0) {
      remove_dataset(name, where);
      const hdf5::DataspaceHandle space(where.check(
          dims.empty() ? H5Screate(H5S_SCALAR)
                       : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
          "cannot make a dataspace"));
      dataset = hdf5::DatasetHandle(where.check(
          H5Dcreate2(group_.get(), key.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                     H5P_DEFAULT),
          "cannot create dataset"));
    }
    if (size > 0) {
      where.check(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values),
                  "cannot write dataset");
    }
  }

  // The existing dataset `name` if it has the same shape and kind of number, so that a
  // dataset rewritten at every observation (a running histogram) is overwritten in place
  // instead of growing the file; an invalid handle otherwise.
  hdf5::DatasetHandle reusable_dataset(const std::string& name, const std::vector<hsize_t>& dims,
                                       hid_t file_type, const hdf5::Location& where) {
    if (series_.find(name) != series_.end() || !link_exists(name, where) ||
        object_type(name, where) != H5I_DATASET) {
      return {};
    }
    hdf5::DatasetHandle dataset(
        where.check(H5Dopen2(group_.get(), name.c_str(), H5P_DEFAULT), "cannot open dataset"));
    const hdf5::DatatypeHandle type(where.check(H5Dget_type(dataset.get()), "cannot read the type"));
    const hdf5::DataspaceHandle space(where.check(H5Dget_space(dataset.get()), "cannot read the shape"));
    const int rank = where.check(H5Sget_simple_extent_ndims(space.get()), "cannot read the shape");
    std::vector<hsize_t> existing(static_cast<std::size_t>(rank));
    where.check(H5Sget_simple_extent_dims(space.get(), existing.data(), nullptr), "cannot read the shape");
    if (existing != dims || H5Tget_class(type.get()) != H5Tget_class(file_type)) {
      return {};
    }
    return dataset;
  }

  void write_attribute(std::string_view name, hid_t file_type, hid_t memory_type, const void* value) {
    const hdf5::Location where = attribute_location(name);
    const std::string key(name);
    if (where.check(H5Aexists(group_.get(), key.c_str()), "cannot look up") > 0) {
      where.check(H5Adelete(group_.get(), key.c_str()), "cannot replace");
    }
    const hdf5::DataspaceHandle space(where.check(H5Screate(H5S_SCALAR), "cannot make a dataspace"));
    const hdf5::AttributeHandle attribute(where.check(
        H5Acreate2(group_.get(), key.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
        "cannot create"));
    where.check(H5Awrite(attribute.get(), memory_type, value), "cannot write");
  }

  std::string file_path_;
  hdf5::GroupHandle group_;
  std::string path_;
  std::map<std::string, Series, std::less<>> series_;
  std::map<std::string, std::unique_ptr<GroupSink>, std::less<>> children_;
};

[[noreturn]] void refuse_existing(const std::string& path) {
  throw std::runtime_error("output file " + path + " exists; pass --overwrite or choose another -o");
}

bool path_exists(const std::string& path) {
  std::error_code error;
  return std::filesystem::exists(std::filesystem::symlink_status(path, error));
}

[[noreturn]] void fail_to_place(const std::string& path, const char* what, int error) {
  throw std::runtime_error("cannot create output file " + path + ": " + what + ": " + std::strerror(error));
}

// Gives the file made at `fresh` the name `path`. create_new: only if `path` does not exist
// (link() refuses an existing name, so no other run can slip in between a check and the
// creation). overwrite: only if no other process has `path` open through HDF5, which holds an
// exclusive flock on a file it writes and a shared one on a file it reads; the old file keeps
// our lock until the new one has replaced it, and its contents are never touched.
void move_into_place(const std::string& fresh, const std::string& path, Hdf5Output::Mode mode) {
  if (mode == Hdf5Output::Mode::create_new) {
    if (::link(fresh.c_str(), path.c_str()) == 0) {
      ::unlink(fresh.c_str());
      return;
    }
    const int error = errno;
    if (error == EEXIST) refuse_existing(path);
    // A file system without hard links: rename, which cannot refuse an existing name, so the
    // check is made just before it.
    if (error != EPERM && error != ENOTSUP && error != EOPNOTSUPP) fail_to_place(path, "link", error);
    if (path_exists(path)) refuse_existing(path);
  }
  const int old_file = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (old_file >= 0 && ::flock(old_file, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(old_file);
    if (error == EWOULDBLOCK) {
      throw std::runtime_error("output file " + path +
                               " is open in another process (a run still writing it, or a reader: it holds the "
                               "file's lock); nothing was changed");
    }
    fail_to_place(path, "lock", error);
  }
  const int renamed = ::rename(fresh.c_str(), path.c_str());
  const int error = errno;
  if (old_file >= 0) ::close(old_file);
  if (renamed != 0) fail_to_place(path, "rename", error);
}

}  // namespace

// Members are destroyed in reverse order: the sinks (and their open groups and datasets)
// are closed before the file.
struct Hdf5Output::File {
  hdf5::FileHandle file;
  std::unique_ptr<GroupSink> root;
};

namespace {

// HDF5 may write dirty metadata (a dataset's new extent, a new chunk's index entry) whenever
// its cache evicts, i.e. at any moment between flushes. A process killed then leaves one
// series of an event extended and another not. With evictions off, metadata reaches the disk
// only at a flush, so a killed run's file shows exactly the state of its last flush (raw data
// written since lies beyond the extents on disk and is invisible). The cache then grows only
// between flushes, which happen at every event.
void disable_metadata_evictions(hid_t file_access) {
  H5AC_cache_config_t config;
  config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  if (H5Pget_mdc_config(file_access, &config) < 0) {
    throw std::runtime_error("cannot read the HDF5 metadata cache configuration");
  }
  config.evictions_enabled = false;
  config.incr_mode = H5C_incr__off;
  config.flash_incr_mode = H5C_flash_incr__off;
  config.decr_mode = H5C_decr__off;
  if (H5Pset_mdc_config(file_access, &config) < 0) {
    throw std::runtime_error("cannot configure the HDF5 metadata cache");
  }
}

}  // namespace

void skip_hdf5_cleanup_at_exit() { (void)H5dont_atexit(); }

std::string staging_path(const std::string& path) {
  const std::filesystem::path target(path);
  std::string name(".");
  name += target.filename().string();
  name += '.';
  name += std::to_string(::getpid());
  name += ".new";
  return (target.parent_path() / name).string();
}

Hdf5Output::Hdf5Output(const std::string& path, Mode mode) : path_(path) {
  hdf5::QuietErrors quiet;
  hdf5::PropertyListHandle access(H5Pcreate(H5P_FILE_ACCESS));
  disable_metadata_evictions(access.get());
  hdf5::FileHandle file;
  if (mode == Mode::resume) {
    if (!path_exists(path)) throw std::runtime_error("cannot continue " + path + ": no such file");
    // HDF5 takes the file's exclusive lock here, so a file another run still writes is refused.
    file = hdf5::FileHandle(H5Fopen(path.c_str(), H5F_ACC_RDWR, access.get()));
    if (file.get() < 0) {
      throw std::runtime_error("cannot open " + path + " to continue it: " + hdf5::last_error_message() +
                               " (is it open in another process?)");
    }
  } else {
    if (mode == Mode::create_new && path_exists(path)) {
      refuse_existing(path);
    }
    // The file is made beside the target and takes its name only once it exists (move_into_place):
    // a creation that fails (a full disk, a missing folder) leaves the target as it was, and an
    // overwrite never truncates a file that another run is writing (H5F_ACC_TRUNC on the target
    // would empty it before finding the other run's lock).
    // The default file-access properties keep the earliest file format: its superblock has no
    // "file is open for writing" flag, so a file left by a killed run opens without h5clear.
    const std::string fresh = staging_path(path);
    file = hdf5::FileHandle(H5Fcreate(fresh.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, access.get()));
    if (file.get() < 0) {
      const std::string reason = hdf5::last_error_message();
      std::error_code ignored;
      const std::filesystem::path folder = std::filesystem::path(path).parent_path();
      if (!folder.empty() && !path_exists(folder.string())) {
        throw std::runtime_error("cannot create output file " + path + ": no folder " + folder.string());
      }
      std::filesystem::remove(fresh, ignored);
      throw std::runtime_error("cannot create output file " + path + ": " + reason);
    }
    if (mode == Mode::staged) {
      staged_path_ = fresh;
    } else {
      try {
        move_into_place(fresh, path, mode);
      } catch (...) {
        file.reset();
        std::error_code ignored;
        std::filesystem::remove(fresh, ignored);
        throw;
      }
    }
  }
  const hdf5::Location where{path, "/"};
  hdf5::GroupHandle root_group(where.check(H5Gopen2(file.get(), "/", H5P_DEFAULT), "cannot open"));
  file_ = std::make_unique<File>();
  file_->file = std::move(file);
  file_->root = std::make_unique<GroupSink>(path, std::move(root_group), "/");
}

Hdf5Output::~Hdf5Output() {
  hdf5::QuietErrors quiet;
  file_.reset();
  if (!staged_path_.empty()) {
    std::error_code ignored;
    std::filesystem::remove(staged_path_, ignored);
  }
}

void Hdf5Output::discard() {
  {
    hdf5::QuietErrors quiet;
    file_.reset();
  }
  std::error_code ignored;
  std::filesystem::remove(staged_path_.empty() ? path_ : staged_path_, ignored);
  staged_path_.clear();
}

void Hdf5Output::commit() {
  if (staged_path_.empty()) throw std::logic_error("Hdf5Output::commit: " + path_ + " is not a staged file");
  flush();
  {
    hdf5::QuietErrors quiet;
    file_->root.reset();
    const hdf5::Location where{path_, "/"};
    where.check(H5Fclose(file_->file.get()), "cannot close");
    (void)file_->file.release();
    file_.reset();
  }
  if (::rename(staged_path_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    throw std::runtime_error("cannot give " + staged_path_ + " the name " + path_ + ": " + std::strerror(error));
  }
  staged_path_.clear();
}

namespace {

// Every dataset under `group` (recursively) whose first dimension is unlimited: the series.
std::vector<SeriesExtent> list_series(hid_t file, const std::string& file_path, const std::string& group) {
  const hdf5::Location where{file_path, group};
  std::vector<SeriesExtent> found;
  const htri_t exists = H5Lexists(file, group.c_str(), H5P_DEFAULT);
  if (group != "/" && exists <= 0) return found;
  struct Visit {
    std::string prefix;
    std::vector<SeriesExtent>* found;
  } visit{group == "/" ? std::string("/") : group + "/", &found};
  const auto each = [](hid_t parent, const char* name, const H5L_info_t* /*info*/, void* data) -> herr_t {
    auto& state = *static_cast<Visit*>(data);
    H5O_info_t object;
    if (H5Oget_info_by_name2(parent, name, &object, H5O_INFO_BASIC, H5P_DEFAULT) < 0) return -1;
    if (object.type != H5O_TYPE_DATASET) return 0;
    const hdf5::DatasetHandle dataset(H5Dopen2(parent, name, H5P_DEFAULT));
    if (dataset.get() < 0) return -1;
    const hdf5::DataspaceHandle space(H5Dget_space(dataset.get()));
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 1 || rank > 2) return 0;
    hsize_t dims[2] = {0, 0};
    hsize_t max_dims[2] = {0, 0};
    if (H5Sget_simple_extent_dims(space.get(), dims, max_dims) < 0) return -1;
    if (max_dims[0] == H5S_UNLIMITED) state.found->push_back({state.prefix + name, dims[0]});
    return 0;
  };
  const hdf5::GroupHandle opened(where.check(H5Gopen2(file, group.c_str(), H5P_DEFAULT), "cannot open"));
  where.check(H5Lvisit(opened.get(), H5_INDEX_NAME, H5_ITER_INC, each, &visit), "cannot list the series");
  std::sort(found.begin(), found.end(), [](const SeriesExtent& a, const SeriesExtent& b) { return a.dataset < b.dataset; });
  return found;
}

}  // namespace

std::vector<SeriesExtent> Hdf5Output::series_extents(const std::string& group) const {
  hdf5::QuietErrors quiet;
  return list_series(file_->file.get(), path_, group);
}

void Hdf5Output::restore_series_extents(const std::string& group, const std::vector<SeriesExtent>& extents) {
  hdf5::QuietErrors quiet;
  const hid_t file = file_->file.get();
  std::map<std::string, std::uint64_t> wanted;
  for (const SeriesExtent& extent : extents) wanted.emplace(extent.dataset, extent.rows);
  const std::vector<SeriesExtent> present_series = list_series(file, path_, group);
  std::map<std::string, std::uint64_t> present_rows;
  for (const SeriesExtent& present : present_series) present_rows.emplace(present.dataset, present.rows);
  // Everything is checked before anything is cut: a file that does not fit its checkpoint is left as it is.
  for (const auto& [dataset, rows] : wanted) {
    const auto present = present_rows.find(dataset);
    if (present == present_rows.end()) {
      throw std::runtime_error(path_ + ": " + dataset + " is missing, but its checkpoint recorded it; nothing was changed");
    }
    if (rows > present->second) {
      throw std::runtime_error(path_ + ": " + dataset + " holds " + std::to_string(present->second) +
                               " rows, fewer than the " + std::to_string(rows) +
                               " its checkpoint recorded (the file was damaged or changed); nothing was changed");
    }
  }
  for (const SeriesExtent& present : present_series) {
    const hdf5::Location where{path_, present.dataset};
    const auto listed = wanted.find(present.dataset);
    if (listed == wanted.end()) {
      where.check(H5Ldelete(file, present.dataset.c_str(), H5P_DEFAULT), "cannot remove a series begun after the checkpoint");
      continue;
    }
    const hdf5::DatasetHandle dataset(where.check(H5Dopen2(file, present.dataset.c_str(), H5P_DEFAULT), "cannot open"));
    const hdf5::DataspaceHandle space(where.check(H5Dget_space(dataset.get()), "cannot read the shape"));
    hsize_t dims[2] = {0, 0};
    where.check(H5Sget_simple_extent_dims(space.get(), dims, nullptr), "cannot read the shape");
    dims[0] = listed->second;
    where.check(H5Dset_extent(dataset.get(), dims), "cannot cut the series back");
  }
}

Sink& Hdf5Output::root() {
  if (!file_) throw std::logic_error("Hdf5Output: " + path_ + " was discarded or committed");
  return *file_->root;
}

void Hdf5Output::flush() { root().flush(); }

}  // namespace thicket
