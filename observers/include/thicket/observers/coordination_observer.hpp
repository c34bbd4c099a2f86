#pragma once
#include "thicket/framework/observer.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

// Mean contacts per particle Z = 2 N_c / N, and Z of the rigid backbone with rattlers
// (iteratively, particles with fewer than `rattler_threshold` contacts) removed.
class CoordinationObserver final : public Observer {
 public:
  static ComponentInfo info();
  explicit CoordinationObserver(const Settings& params);

  [[nodiscard]] Needs needs() const override { return Need::contacts; }
  void observe(const SnapshotView& snapshot, Sink& sink) override;
  void end_run(Sink& sink, Summary& summary, const std::string& prefix) override;

 private:
  std::int64_t rattler_threshold_;
  SeriesStatistics statistics_;
};

// Z without rattlers: the mean contact number over the particles left after repeatedly
// removing every particle with fewer than `threshold` contacts among the remaining ones.
// Returns {Z, number of non-rattlers}; Z is 0 when nothing remains.
struct BackboneCoordination {
  double z = 0.0;
  std::size_t particles = 0;
};
[[nodiscard]] BackboneCoordination coordination_without_rattlers(std::size_t particle_count,
                                                                 std::span<const ContactRecord> contacts,
                                                                 std::int64_t threshold);

}  // namespace thicket::observers
