#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/framework/sink.hpp"

namespace thicket {

// Where a new file that will be named `path` is written first: beside it (a rename stays inside
// one file system), hidden, and named by the process so that two processes never share it. The
// writers here give it the name `path` only once it exists (Hdf5Output) or is complete.
[[nodiscard]] std::string staging_path(const std::string& path);

// Keeps the HDF5 library from closing, at process exit, files its callers could not close: a file
// whose close failed (a full disk) stays in HDF5's table, and closing it again from exit() crashes
// inside the library (H5F__close_cb, HDF5 1.10). Every file here is flushed at each event and
// closed by its owner, so nothing is lost. Call first in main(), before any other HDF5 use.
void skip_hdf5_cleanup_at_exit();

// The run's output file. Layout (docs/output-format.md):
//   /            attributes: format, thicket_version, git_commit, seed, status
//   /scene       the resolved scene as YAML text
//   /observers/<name>/...   one group per observer (strain, step, time axes + its series)
//   /final/      the final configuration (id, position, diameter, velocity, ...)
// Written with the oldest HDF5 file format so a process killed between flushes leaves a
// file that h5py can open with everything up to the last flush.
// One extendable series of a file and its number of rows (a checkpoint records them, so that a
// resumed run cuts the series back to where the checkpoint stood).
struct SeriesExtent {
  std::string dataset;  // absolute path in the file
  std::uint64_t rows = 0;
};

class Hdf5Output {
 public:
  // create_new: a new file; overwrite: a new file that replaces an existing one (not one that
  // another process holds); resume: the existing file, opened for writing, to continue it;
  // staged: a new file written beside `path` that takes the name only at commit() (a
  // checkpoint: the previous one stays whole until the new one is).
  enum class Mode { create_new, overwrite, resume, staged };
  // Throws std::runtime_error if the file exists and mode is create_new, or cannot be created
  // (or, for resume, opened for writing).
  Hdf5Output(const std::string& path, Mode mode);
  ~Hdf5Output();
  Hdf5Output(const Hdf5Output&) = delete;
  Hdf5Output& operator=(const Hdf5Output&) = delete;

  [[nodiscard]] Sink& root();
  void flush();
  [[nodiscard]] const std::string& path() const { return path_; }

  // The extendable series under `group` (e.g. "/observers") with their rows, sorted by path.
  [[nodiscard]] std::vector<SeriesExtent> series_extents(const std::string& group) const;
  // Cuts every extendable series under `group` back to the rows `extents` gives it, and
  // removes the ones `extents` does not list (made after it was taken). Call before the first
  // write under `group`. Throws if a listed series is missing or shorter than listed.
  void restore_series_extents(const std::string& group, const std::vector<SeriesExtent>& extents);
  // Closes and removes a file this object created (create_new, overwrite) that holds nothing
  // worth keeping: its header could not be written (a full disk).
  void discard();
  // Mode staged: closes the file and gives it its name (replacing the previous file of that
  // name). A staged file destroyed without commit() is removed.
  void commit();

 private:
  struct File;
  std::string path_;
  std::string staged_path_;  // where a staged file is written until commit()
  std::unique_ptr<File> file_;
};

// Reading back what a run wrote (a restart from /final/, the graph command, tests).
class Hdf5Input {
 public:
  explicit Hdf5Input(const std::string& path);  // throws std::runtime_error naming the file
  ~Hdf5Input();
  Hdf5Input(const Hdf5Input&) = delete;
  Hdf5Input& operator=(const Hdf5Input&) = delete;

  [[nodiscard]] bool exists(const std::string& object_path) const;
  // Reads a dataset of any real or integer type, converting; shape returned through `shape`.
  [[nodiscard]] std::vector<double> read_reals(const std::string& dataset,
                                               std::vector<std::size_t>* shape = nullptr) const;
  [[nodiscard]] std::vector<std::int64_t> read_integers(const std::string& dataset,
                                                        std::vector<std::size_t>* shape = nullptr) const;
  [[nodiscard]] std::vector<Vec3> read_vectors(const std::string& dataset) const;  // N x 3
  [[nodiscard]] std::string read_text(const std::string& dataset) const;
  [[nodiscard]] std::string attribute_text(const std::string& object_path, const std::string& name) const;
  [[nodiscard]] double attribute_real(const std::string& object_path, const std::string& name) const;
  // The names of the groups directly under `group_path`, sorted.
  [[nodiscard]] std::vector<std::string> child_groups(const std::string& group_path) const;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  struct File;
  std::string path_;
  std::unique_ptr<File> file_;
};

}  // namespace thicket
