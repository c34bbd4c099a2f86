#include "thicket/physics/adaptive_timestep.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace thicket::physics {

AdaptiveTimestep::AdaptiveTimestep(AdaptiveTimestepSettings settings)
    : settings_(settings) {
  if (!(settings_.ceiling > 0.0) || !std::isfinite(settings_.ceiling)) {
    throw std::invalid_argument("AdaptiveTimestep: the ceiling must be positive and finite");
  }
  if (!(settings_.target_step_fraction > 0.0)) {
    throw std::invalid_argument("AdaptiveTimestep: the target step fraction must be positive");
  }
  if (settings_.max_halvings < 0 || settings_.steps_between_increases < 1) {
    throw std::invalid_argument("AdaptiveTimestep: negative halvings or increase interval");
  }
}

double AdaptiveTimestep::timestep() const { return std::ldexp(settings_.ceiling, -halvings_); }

void AdaptiveTimestep::set_ceiling(double ceiling) {
  if (!(ceiling > 0.0) || !std::isfinite(ceiling)) {
    throw std::invalid_argument("AdaptiveTimestep: the ceiling must be positive and finite");
  }
  settings_.ceiling = ceiling;
}

bool AdaptiveTimestep::update(double step_fraction, const Clock& clock) {
  // A non-finite state is not a reason to change the step: the guard names it.
  if (!std::isfinite(step_fraction)) return false;
  const double target = settings_.target_step_fraction;
  int halvings = halvings_;
  if (step_fraction > target) {
    // The motion scales with the step: halve until it is back under the target.
    double projected = step_fraction;
    while (projected > target && halvings < settings_.max_halvings) {
      projected *= 0.5;
      ++halvings;
    }
  } else if (halvings > 0 && clock.step - last_change_step_ >= settings_.steps_between_increases &&
             2.0 * step_fraction <= 0.5 * target) {
    --halvings;
  }
  if (halvings == halvings_) return false;
  const double previous = timestep();
  halvings_ = halvings;
  changes_.push_back(TimestepChange{clock, previous, timestep(), step_fraction});
  last_change_step_ = clock.step;
  return true;
}

void write_timestep_changes(Sink& group, std::span<const TimestepChange> changes) {
  const std::size_t n = changes.size();
  group.set_attribute("count", static_cast<std::int64_t>(n));
  if (n == 0) return;
  std::vector<std::int64_t> steps(n);
  std::vector<double> time(n), strain(n), from(n), to(n), fraction(n);
  for (std::size_t c = 0; c < n; ++c) {
    steps[c] = changes[c].clock.step;
    time[c] = changes[c].clock.time;
    strain[c] = changes[c].clock.strain;
    from[c] = changes[c].from;
    to[c] = changes[c].to;
    fraction[c] = changes[c].step_fraction;
  }
  group.write("step", std::span<const std::int64_t>(steps), {n});
  group.write("time", std::span<const double>(time), {n});
  group.write("strain", std::span<const double>(strain), {n});
  group.write("from", std::span<const double>(from), {n});
  group.write("to", std::span<const double>(to), {n});
  group.write("step_fraction", std::span<const double>(fraction), {n});
}

void AdaptiveTimestep::write_checkpoint(Sink& state) const {
  write_value(state, "ceiling", settings_.ceiling);
  write_value(state, "halvings", std::int64_t{halvings_});
  write_value(state, "last_change_step", last_change_step_);
  std::vector<double> rows;
  for (const TimestepChange& change : changes_) {
    rows.insert(rows.end(), {static_cast<double>(change.clock.step), change.clock.time, change.clock.strain,
                             change.from, change.to, change.step_fraction});
  }
  state.write("changes", std::span<const double>(rows), {changes_.size(), 6});
}

void AdaptiveTimestep::read_checkpoint(const StateReader& state) {
  settings_.ceiling = state.real("ceiling");
  halvings_ = static_cast<int>(state.integer("halvings"));
  last_change_step_ = state.integer("last_change_step");
  const std::vector<double> rows = state.reals("changes");
  if (rows.size() % 6 != 0) throw std::runtime_error(state.path() + "/changes: not rows of 6 values");
  changes_.clear();
  for (std::size_t r = 0; r < rows.size(); r += 6) {
    changes_.push_back({.clock = {.step = static_cast<std::int64_t>(rows[r]), .time = rows[r + 1], .strain = rows[r + 2]},
                        .from = rows[r + 3],
                        .to = rows[r + 4],
                        .step_fraction = rows[r + 5]});
  }
}

}  // namespace thicket::physics
