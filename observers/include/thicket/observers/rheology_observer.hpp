#pragma once
#include "thicket/framework/observer.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

// The stress of the suspension (docs/observers.md): the relative viscosity and each part's
// share of it, the normal stress differences and the particle pressure.
class RheologyObserver final : public Observer {
 public:
  static ComponentInfo info();
  explicit RheologyObserver(const Settings& params);

  [[nodiscard]] Needs needs() const override { return Need::stress; }
  void begin_run(const RunInfo& run, Sink& sink) override;
  void observe(const SnapshotView& snapshot, Sink& sink) override;
  void end_run(Sink& sink, Summary& summary, const std::string& prefix) override;

 private:
  SeriesStatistics statistics_;
};

}  // namespace thicket::observers
