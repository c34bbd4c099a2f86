#pragma once
#include <cstddef>
#include <optional>
#include <span>

#include "thicket/framework/friction_law.hpp"
#include "thicket/framework/observer.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

// How many contacts of one snapshot are where, by the forces (frictional, mobilized) and by the
// physics' own state flags (sticking, sliding).
struct MobilizationCounts {
  std::size_t contacts = 0;
  std::size_t frictional = 0;  // friction active: mu > 0 and |F^C_n| > F_CLM
  std::size_t mobilized = 0;   // frictional and |F_t| >= (1 - tolerance) cap
  std::size_t sticking = 0;    // state flag
  std::size_t sliding = 0;     // state flag
};
// Against the contact term's own law (ModelView::friction), with the load |F^C_n| of a contact.
[[nodiscard]] MobilizationCounts count_mobilization(std::span<const ContactRecord> contacts, const FrictionLaw& law,
                                                    double tolerance);

// The fractions of contacts with friction active and at the Coulomb limit (the paper's
// mobilized contacts and the CLM frictional fraction f), per snapshot, with steady means.
class MobilizationObserver final : public Observer {
 public:
  // Requires the contact term (ComponentInfo::requires_force_terms): a scene without
  // forces.contact is refused at the observer's `type` (there is no Coulomb limit to measure against).
  static ComponentInfo info();
  explicit MobilizationObserver(const Settings& params);

  [[nodiscard]] Needs needs() const override { return Need::contacts; }
  void begin_run(const RunInfo& run, Sink& sink) override;
  void observe(const SnapshotView& snapshot, Sink& sink) override;
  void end_run(Sink& sink, Summary& summary, const std::string& prefix) override;
  [[nodiscard]] bool resumable() const override { return true; }
  void write_checkpoint(Sink& state) const override;
  void read_checkpoint(const StateReader& state) override;

 private:
  void write_onset_stress(const SnapshotView& snapshot, Sink& sink) const;

  double tolerance_;
  std::optional<FrictionLaw> law_;  // the physics' (RunInfo::model), at begin_run
  bool first_snapshot_ = true;
  SeriesStatistics statistics_;
};

}  // namespace thicket::observers
