#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "thicket/framework/hdf5_output.hpp"
#include "thicket/framework/sink.hpp"
#include "thicket/framework/snapshot.hpp"

namespace thicket::observers {

// The contact lists of kept snapshots, stored in the run's output so that graphs can be
// exported and analysed after the run (`thicket graph OUT.h5 --snapshot K`). Layout under the
// observer's group (docs/force-networks.md):
//   grains/{id, radius, species}               once (they do not change during a run)
//   snapshot_<k>/ attributes strain, step, time, shear_offset; datasets box_size (3),
//                 position (N x 3), i, j (K, indices into grains), normal_contact,
//                 normal_lubrication (K), tangential (K x 3), state (K: 0 frictionless,
//                 1 sticking, 2 sliding), branch (K x 3), image (K x 3)
//   attribute snapshots_kept = the number of snapshot groups written
class ContactArchiveWriter {
 public:
  // Needs positions and contacts in the snapshot.
  void write(const SnapshotView& snapshot, Sink& group);
  [[nodiscard]] std::int64_t kept() const { return kept_; }
  // A resumed run continues the numbering where its checkpoint stood.
  void continue_after(std::int64_t kept) { kept_ = kept; }

 private:
  std::int64_t kept_ = 0;
};

// One stored snapshot read back; view() is a SnapshotView over it (positions and contacts).
class ArchivedSnapshot {
 public:
  [[nodiscard]] SnapshotView view() const;
  [[nodiscard]] std::int64_t index() const { return index_; }

  // `index` < 0 means the last one kept. Throws std::runtime_error naming what is missing.
  static ArchivedSnapshot read(const Hdf5Input& file, const std::string& group, std::int64_t index);
  // The number of snapshots kept in `group` (0 if none).
  static std::int64_t count(const Hdf5Input& file, const std::string& group);

 private:
  std::int64_t index_ = 0;
  Clock clock_;
  BoxView box_;
  std::vector<std::uint64_t> ids_;
  std::vector<double> radii_;
  std::vector<std::uint8_t> species_;
  std::vector<Vec3> positions_;
  std::vector<ContactRecord> contacts_;
};

}  // namespace thicket::observers
