#pragma once
#include <array>
#include <span>
#include <string_view>

#include "thicket/framework/observer.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

// The stress of the suspension (docs/observers.md, "rheology"): each part of the stress tensor,
// the relative viscosity and each part's share of it, the normal stress differences, the
// particle pressure, and the largest and mean overlap of the contacts.
class RheologyObserver final : public Observer {
 public:
  static ComponentInfo info();
  explicit RheologyObserver(const Settings& params);

  [[nodiscard]] Needs needs() const override { return Need::stress | Need::contacts; }
  void begin_run(const RunInfo& run, Sink& sink) override;
  void observe(const SnapshotView& snapshot, Sink& sink) override;
  void end_run(Sink& sink, Summary& summary, const std::string& prefix) override;
  [[nodiscard]] bool resumable() const override { return true; }
  void write_checkpoint(Sink& state) const override;
  void read_checkpoint(const StateReader& state) override;

 private:
  SeriesStatistics statistics_;
};

// The six independent components of a symmetric tensor, in the column order of the
// `stress_<part>` series: xx, yy, zz, xy, xz, yz.
inline constexpr std::array<std::string_view, 6> symmetric_component_names{"xx", "yy", "zz", "xy", "xz", "yz"};
[[nodiscard]] std::array<double, 6> symmetric_components(const Mat3& tensor);

// The contacts' overlaps delta in units of the smallest diameter in the snapshot, d_s:
// the largest and the mean over the contacts. Without contacts the largest is 0 (nothing
// overlaps) and the mean is undefined (NaN).
struct OverlapFigures {
  double max = 0.0;
  double mean = 0.0;
};
[[nodiscard]] OverlapFigures overlap_figures(std::span<const ContactRecord> contacts, std::span<const double> radii);

}  // namespace thicket::observers
