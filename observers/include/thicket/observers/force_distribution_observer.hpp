#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "thicket/framework/accumulators.hpp"
#include "thicket/framework/observer.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/observers/density_ensemble.hpp"
#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

// The distribution of contact forces (the paper's Fig. 4, physics.md "Observables"): per
// snapshot the density P(theta) of theta = F_n/<F_n> over that snapshot's contacts, its mean
// and standard deviation over snapshots, the same for |F_t|/<|F_t|>, and P(theta) split by
// contact state. Every number is defined in docs/observers.md.
class ForceDistributionObserver final : public Observer {
 public:
  static ComponentInfo info();
  explicit ForceDistributionObserver(const Settings& params);

  [[nodiscard]] Needs needs() const override {
    return with_near_contacts_ ? Need::contacts | Need::near_contacts : Needs(Need::contacts);
  }
  void begin_run(const RunInfo& run, Sink& sink) override;
  void observe(const SnapshotView& snapshot, Sink& sink) override;
  void end_run(Sink& sink, Summary& summary, const std::string& prefix) override;
  [[nodiscard]] bool resumable() const override { return true; }
  void write_checkpoint(Sink& state) const override;
  void read_checkpoint(const StateReader& state) override;

 private:
  static constexpr std::size_t state_count = 3;  // ContactState: frictionless, sticking, sliding

  void observe_normal(std::span<const ContactRecord> contacts, double mean_force, Sink& sink);
  void observe_tangential(std::span<const ContactRecord> contacts, double mean_force, Sink& sink);
  void mark_normal_undefined(Sink& sink);
  [[nodiscard]] double normal_force(const ContactRecord& contact) const;

  // run_normalised: P(theta) also with theta = F_n / <F_n>_run over every contact of every
  // observed snapshot, at the end of the run.
  void write_run_normalised(Sink& sink, Summary& summary, const std::string& prefix);

  bool contact_force_only_;   // normal_force: contact (F^C_n alone) instead of total
  bool run_normalised_;
  // pairs: within_gap_min: the near contacts (0 <= h < h_min) join the contacts, in pairs_.
  bool with_near_contacts_;
  std::vector<ContactRecord> pairs_;
  // With run_normalised: every observed normal force, snapshot after snapshot, and where each
  // snapshot's forces begin.
  std::vector<double> observed_forces_;
  std::vector<std::size_t> snapshot_starts_;
  bool tangential_enabled_ = false;  // the model's contacts have friction (RunInfo::model)
  Histogram normal_;
  Histogram tangential_;
  std::array<Histogram, state_count> by_state_;
  DensityEnsemble normal_densities_;
  DensityEnsemble tangential_densities_;
  std::array<DensityEnsemble, state_count> state_densities_;
  SeriesStatistics statistics_;
};

}  // namespace thicket::observers
