#pragma once
#include "thicket/framework/sink.hpp"
#include "thicket/framework/state_reader.hpp"
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "thicket/framework/clock.hpp"
#include "thicket/framework/sink.hpp"
#include "thicket/physics/particle_system.hpp"

namespace thicket::physics {

// Which overlap statistic the rule holds at its target.
enum class OverlapStatistic : std::uint8_t {
  mean,  // the mean over the contacts of one step of delta/d_s, averaged over the window's steps
  max,   // the largest delta/d_s of one step, averaged over the window's steps
};

// `forces.contact.stiffness: auto` (docs/physics.md, "Stiffness that follows the stress").
struct StiffnessRuleSettings {
  double target_overlap = 1e-3;  // of d_s
  OverlapStatistic statistic = OverlapStatistic::mean;
  double initial_stiffness = 1e5;
  double window_strain = 0.1;  // the strain over which one measurement is averaged
  // The last change is made on the step before the strain reaches `until`, so every step from
  // `until` on uses the final k_n (the observers average from there).
  double until_strain = 1.0;
  double tolerance = 0.25;  // no change while |measured / target - 1| <= tolerance
  double smallest_stiffness = 1e2;
  double largest_stiffness = 1e12;
  // At most this factor per window: the hard-sphere scaling (overlap ~ 1/k_n) that the update
  // assumes fails for soft, jammed states, and a jump of k_n is an impulse on every contact.
  double max_factor = 10.0;
  // A step whose largest overlap passes this (of d_s) ends the window at once, so a start that
  // is far too soft is stiffened before the blow-up guard's bound (0.1) is reached.
  double emergency_overlap = 0.05;
  // End the run (RunStoppedByScene) when the warm-up ends off target with k_n at its bound or
  // the state jammed (off_target_at_end): what it would average is not a hard-sphere state.
  bool stop_off_target = false;
};

// The per-step overlaps the rule reads (from the contact term's last evaluation).
struct OverlapSample {
  std::size_t contacts = 0;
  double overlap_sum = 0.0;  // sum of delta over the contacts (length units)
  double largest_overlap = 0.0;
};

// What the rule acts on: the contact term's k_n and the overlaps of its last evaluation.
class AdjustableStiffness {
 public:
  virtual ~AdjustableStiffness() = default;
  AdjustableStiffness() = default;
  AdjustableStiffness(const AdjustableStiffness&) = delete;
  AdjustableStiffness& operator=(const AdjustableStiffness&) = delete;

  [[nodiscard]] virtual double stiffness() const = 0;
  // k_n from the next evaluation on. Every tangential force is kept: the stored stretches are
  // rescaled by k_old/k_new, so F_t = -k_t s is the same before and after (only the normal
  // force, k_n delta, jumps with k_n, and the overlaps relax to it within a contact time).
  virtual void set_stiffness(double stiffness) = 0;
  // The overlaps of the contacts of the last evaluation, for the particles it was given.
  [[nodiscard]] virtual OverlapSample overlap_sample(const ParticleSystem& particles) const = 0;
  // The rule the scene asked this term's k_n to follow (`stiffness: auto`), if any.
  [[nodiscard]] virtual std::optional<StiffnessRuleSettings> requested_rule() const { return std::nullopt; }
};

struct StiffnessChange {
  Clock clock;  // after the step whose window decided it; the new k_n applies from the next step
  double from = 0.0;
  double to = 0.0;
  double measured = 0.0;  // the window's statistic (of d_s) that decided it
  double window_strain = 0.0;  // the strain the window covered
};

// Measures the overlap statistic over windows of strain and, before `until`, rescales k_n so
// that it meets the target: k_new = k_old measured/target, which is exact in the hard-sphere
// limit, where the forces do not depend on k_n and the overlaps scale as F/k_n. Once within a
// factor 3 of the target it uses the mean of the windows' loads (measured x k_n) instead of the
// last window's, so that the k_n it holds does not depend on one window's fluctuation. Bounded
// per window (max_factor) and overall (smallest/largest stiffness). After `until` it holds k_n.
class StiffnessRule {
 public:
  StiffnessRule(StiffnessRuleSettings settings, double smallest_diameter);

  [[nodiscard]] double stiffness() const { return stiffness_; }
  [[nodiscard]] const StiffnessRuleSettings& settings() const { return settings_; }
  // After a step that ended at `clock`, with `step_strain` the strain one step adds: the new
  // k_n when the window just closed asks for one (from the next step on), nullopt otherwise.
  std::optional<double> update(const OverlapSample& sample, const Clock& clock, double step_strain);
  // True once the last window before `until` has closed: k_n is final.
  [[nodiscard]] bool settled() const { return settled_; }
  [[nodiscard]] const std::vector<StiffnessChange>& changes() const { return changes_; }
  // The statistic of the last closed window (of d_s), and how many windows closed.
  [[nodiscard]] std::optional<double> last_measured() const { return last_measured_; }
  [[nodiscard]] std::int64_t windows() const { return windows_; }
  // How the overlap answered k_n: the exponent x of overlap ~ k_n^-x between the second window
  // with contacts and the latest one, once k_n differs between them by at least 100x (so that the flow's own
  // change over the windows, e.g. the stress building up after the start, cannot pass for
  // it). Hard spheres give 1 (the forces do not depend on k_n), binary collisions 1/2, a
  // jammed solid 0 (its overlaps are set by geometry).
  [[nodiscard]] std::optional<double> response_exponent() const { return response_exponent_; }
  // The overlaps stopped answering k_n (exponent below 0.2): the state is jammed at this
  // volume fraction, it has no hard-sphere limit, and the rule no longer raises k_n.
  [[nodiscard]] bool jammed() const { return jammed_; }
  // Once settled: the last window off its target (beyond the tolerance) and k_n unable to follow
  // it (held at its bound, or not raised on a jammed state): the k_n the run goes on with does
  // not give the overlap asked for. Empty before settling or when on target.
  [[nodiscard]] std::optional<std::string> off_target_at_end() const;
  // Why k_n is what it is, in one sentence (for the facts and the summary).
  [[nodiscard]] std::string explanation() const;

  // Checkpoints: the window in progress, the loads and changes so far, every flag.
  void write_checkpoint(Sink& state) const;
  void read_checkpoint(const StateReader& state);

 private:
  StiffnessRuleSettings settings_;
  double smallest_diameter_;
  double stiffness_;
  double window_start_strain_ = 0.0;
  double statistic_sum_ = 0.0;
  std::int64_t steps_in_window_ = 0;  // the window's steps with contacts
  std::int64_t window_steps_ = 0;     // all its steps
  std::int64_t windows_ = 0;
  std::optional<double> last_measured_;
  bool settled_ = false;
  bool bounded_ = false;  // the last change was cut to a bound
  double bounded_wanted_ = 0.0;  // the k_n that change asked for
  bool jammed_ = false;
  // The loads (measured overlap x k_n) of the windows since the overlaps came within a factor 3
  // of the target, with the k_n of each: the mean of those at about the current k_n sets it.
  struct WindowLoad {
    double load;
    double stiffness;
  };
  std::vector<WindowLoad> loads_;
  std::optional<double> response_exponent_;
  // The second window with contacts, to measure the response against.
  std::int64_t measured_windows_ = 0;
  double reference_stiffness_ = 0.0;
  std::optional<double> reference_measured_;
  std::vector<StiffnessChange> changes_;
};

// The rule's settings and changes as datasets and attributes (docs/output-format.md).
void write_stiffness_history(Sink& group, const StiffnessRule& rule);

[[nodiscard]] std::string to_string(OverlapStatistic statistic);

}  // namespace thicket::physics
