#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "thicket/framework/clock.hpp"

namespace thicket {

// How far one step moves the clock: the scheduler converts strain events into step counts.
struct StepRate {
  double timestep = 0.0;
  double strain_per_step = 0.0;  // shear_rate * timestep; 0 when there is no flow
};

// When an observer is due. Small composable objects (after HOOMD-blue's Trigger).
class Trigger {
 public:
  static constexpr std::int64_t never = std::numeric_limits<std::int64_t>::max();
  virtual ~Trigger() = default;
  // Does it fire at this clock?
  [[nodiscard]] virtual bool fires(const Clock& clock, const StepRate& rate) const = 0;
  // Steps from `clock` to the next clock at which it may fire, > 0; `never` if none.
  [[nodiscard]] virtual std::int64_t steps_until_next(const Clock& clock, const StepRate& rate) const = 0;
};

using TriggerPtr = std::unique_ptr<Trigger>;

// Fires every n steps (at steps n, 2n, ...).
[[nodiscard]] TriggerPtr every_steps(std::int64_t n);
// Fires at the first step on or after each multiple of `strain` (strain, 2 strain, ...).
[[nodiscard]] TriggerPtr every_strain(double strain);
// Fires at the first step on or after each listed strain.
[[nodiscard]] TriggerPtr at_strains(std::vector<double> strains);
// Fires at every step from the first one on or after `strain` (combine with And).
[[nodiscard]] TriggerPtr after_strain(double strain);
[[nodiscard]] TriggerPtr all_of(std::vector<TriggerPtr> triggers);
[[nodiscard]] TriggerPtr any_of(std::vector<TriggerPtr> triggers);

// Steps of `rate` from `clock` until it first reaches `strain`; 0 when it has. Exact integer
// arithmetic with a relative tolerance, so 0.1 + 0.1 + 0.1 strain lands on the right step.
[[nodiscard]] std::int64_t steps_to_strain(double strain, const Clock& clock, const StepRate& rate);

}  // namespace thicket
