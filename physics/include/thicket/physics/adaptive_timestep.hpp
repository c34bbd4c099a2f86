#pragma once
#include "thicket/framework/sink.hpp"
#include "thicket/framework/state_reader.hpp"
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "thicket/framework/clock.hpp"
#include "thicket/framework/sink.hpp"

namespace thicket::physics {

// How `timestep: auto` follows the state (docs/physics.md, "Adaptive time step").
struct AdaptiveTimestepSettings {
  // The step from the model's time scales (timestep_rule.hpp): never exceeded.
  double ceiling = 0.0;
  // The largest motion relative to the imposed flow one step may take, as a fraction of the
  // particle's diameter: a tenth of the blow-up bound (0.1, BlowUpBounds::max_step_fraction)
  // and of the neighbour skin (0.15 d_s), so no contact is missed between list builds.
  double target_step_fraction = 0.01;
  // The smallest step is ceiling / 2^max_halvings; a state that needs less is blowing up, and
  // the guard stops it with its message.
  int max_halvings = 10;
  // A step is doubled back at most this often, so a state near the threshold does not
  // alternate between two sizes every step.
  std::int64_t steps_between_increases = 100;
};

struct TimestepChange {
  Clock clock;  // after the step that decided the change; the new size applies from the next
  double from = 0.0;
  double to = 0.0;
  double step_fraction = 0.0;  // the largest |v - u_inf| dt / d at `from` that decided it
};

// The step size of an adaptive run, in powers of two below the ceiling: halved as soon as a
// particle moves more than target_step_fraction of its diameter per step, doubled back when
// even the doubled step would move every particle less than half of that.
class AdaptiveTimestep {
 public:
  explicit AdaptiveTimestep(AdaptiveTimestepSettings settings);

  [[nodiscard]] double timestep() const;
  [[nodiscard]] const AdaptiveTimestepSettings& settings() const { return settings_; }
  // A new ceiling (the model's time scales changed: a new k_n), keeping the halvings the
  // motion asked for.
  void set_ceiling(double ceiling);
  // After a step of timestep() that moved the particles by at most step_fraction of their
  // diameters (relative to the flow): true when the size changes for the next step.
  bool update(double step_fraction, const Clock& clock);
  [[nodiscard]] const std::vector<TimestepChange>& changes() const { return changes_; }

  // Checkpoints: the ceiling, the halvings, the last change and the changes so far.
  void write_checkpoint(Sink& state) const;
  void read_checkpoint(const StateReader& state);

 private:
  AdaptiveTimestepSettings settings_;
  int halvings_ = 0;
  std::int64_t last_change_step_ = 0;
  std::vector<TimestepChange> changes_;
};

// The changes as columns step, time, strain, from, to, step_fraction (docs/output-format.md).
void write_timestep_changes(Sink& group, std::span<const TimestepChange> changes);

}  // namespace thicket::physics
