#pragma once
#include <cstddef>
#include <optional>
#include <span>

#include "thicket/framework/observer.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

// The contact term's Coulomb bound as the scene sets it (forces.contact: friction, critical_load,
// cap; docs/physics.md "contact"), with the load |F^C_n| of a contact.
struct CoulombLimit {
  double friction = 0.0;       // mu
  double critical_load = 0.0;  // F_CLM
  bool reduced_cap = false;    // cap: reduced, mu (|F_n| - F_CLM), instead of mu |F_n|

  // Throws std::runtime_error when the scene has no forces.contact term.
  [[nodiscard]] static CoulombLimit from_scene(const Settings& scene);
  // The critical load model: friction acts only while mu > 0 and |F_n| > F_CLM.
  [[nodiscard]] bool friction_active(double load) const { return friction > 0.0 && load > critical_load; }
  [[nodiscard]] double cap(double load) const { return friction * (reduced_cap ? load - critical_load : load); }
};

// How many contacts of one snapshot are where, by the forces (frictional, mobilized) and by the
// physics' own state flags (sticking, sliding).
struct MobilizationCounts {
  std::size_t contacts = 0;
  std::size_t frictional = 0;  // friction active: mu > 0 and |F^C_n| > F_CLM
  std::size_t mobilized = 0;   // frictional and |F_t| >= (1 - tolerance) cap
  std::size_t sticking = 0;    // state flag
  std::size_t sliding = 0;     // state flag
};
[[nodiscard]] MobilizationCounts count_mobilization(std::span<const ContactRecord> contacts, const CoulombLimit& limit,
                                                    double tolerance);

// The fractions of contacts with friction active and at the Coulomb limit (the paper's
// mobilized contacts and the CLM frictional fraction f), per snapshot, with steady means.
class MobilizationObserver final : public Observer {
 public:
  static ComponentInfo info();
  explicit MobilizationObserver(const Settings& params);
  // Registry scene check: a mobilization observer in a scene without forces.contact is a
  // ConfigError at that observer's `type` (there is no Coulomb limit to measure against).
  static void check_scene(const Settings& scene);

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
  std::optional<CoulombLimit> limit_;  // from the scene, at begin_run
  bool first_snapshot_ = true;
  SeriesStatistics statistics_;
};

}  // namespace thicket::observers
