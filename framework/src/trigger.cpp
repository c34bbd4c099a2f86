#include "thicket/framework/trigger.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace thicket {
namespace {

// Strains are compared with a tolerance relative to one step's strain, so that accumulated
// round-off (0.1 + 0.1 + 0.1 != 0.3) never moves an event by a step.
constexpr double step_tolerance = 1e-6;

// Steps from `strain` until the clock first reaches `target` (at least 1).
std::int64_t steps_to_reach(double target, double strain, const StepRate& rate) {
  if (rate.strain_per_step <= 0.0) {
    return Trigger::never;
  }
  const double steps = (target - strain) / rate.strain_per_step;
  const auto n = static_cast<std::int64_t>(std::ceil(steps - step_tolerance));
  return std::max<std::int64_t>(n, 1);
}

// True when `strain` is the first clock on or after `target`: reached it, and one step ago had not.
bool first_step_on_or_after(double target, double strain, const StepRate& rate) {
  const double tol = step_tolerance * rate.strain_per_step;
  return strain >= target - tol && strain - rate.strain_per_step < target - tol;
}

class EverySteps final : public Trigger {
 public:
  explicit EverySteps(std::int64_t n) : n_(n) {
    if (n <= 0) throw std::invalid_argument("every_steps: n must be >= 1");
  }
  bool fires(const Clock& clock, const StepRate&) const override { return clock.step > 0 && clock.step % n_ == 0; }
  std::int64_t steps_until_next(const Clock& clock, const StepRate&) const override {
    return n_ - clock.step % n_;
  }

 private:
  std::int64_t n_;
};

class EveryStrain final : public Trigger {
 public:
  explicit EveryStrain(double interval) : interval_(interval) {
    if (!(interval > 0.0)) throw std::invalid_argument("every_strain: interval must be > 0");
  }
  bool fires(const Clock& clock, const StepRate& rate) const override {
    if (rate.strain_per_step <= 0.0) return false;
    const double k = std::round(clock.strain / interval_);
    return k >= 1.0 && first_step_on_or_after(k * interval_, clock.strain, rate);
  }
  std::int64_t steps_until_next(const Clock& clock, const StepRate& rate) const override {
    if (rate.strain_per_step <= 0.0) return never;
    const double tol = step_tolerance * rate.strain_per_step;
    const double next = (std::floor((clock.strain + tol) / interval_) + 1.0) * interval_;
    return steps_to_reach(next, clock.strain, rate);
  }

 private:
  double interval_;
};

class AtStrains final : public Trigger {
 public:
  explicit AtStrains(std::vector<double> strains) : strains_(std::move(strains)) {
    std::sort(strains_.begin(), strains_.end());
  }
  bool fires(const Clock& clock, const StepRate& rate) const override {
    return std::any_of(strains_.begin(), strains_.end(), [&](double s) {
      return s > 0.0 && first_step_on_or_after(s, clock.strain, rate);
    });
  }
  std::int64_t steps_until_next(const Clock& clock, const StepRate& rate) const override {
    const double tol = step_tolerance * rate.strain_per_step;
    for (double s : strains_) {
      if (s > clock.strain + tol) return steps_to_reach(s, clock.strain, rate);
    }
    return never;
  }

 private:
  std::vector<double> strains_;
};

class AfterStrain final : public Trigger {
 public:
  explicit AfterStrain(double strain) : strain_(strain) {}
  bool fires(const Clock& clock, const StepRate& rate) const override {
    return clock.strain >= strain_ - step_tolerance * rate.strain_per_step;
  }
  std::int64_t steps_until_next(const Clock& clock, const StepRate& rate) const override {
    if (fires(clock, rate)) return 1;
    return steps_to_reach(strain_, clock.strain, rate);
  }

 private:
  double strain_;
};

class AllOf final : public Trigger {
 public:
  explicit AllOf(std::vector<TriggerPtr> t) : triggers_(std::move(t)) {}
  bool fires(const Clock& clock, const StepRate& rate) const override {
    return std::all_of(triggers_.begin(), triggers_.end(), [&](const TriggerPtr& t) { return t->fires(clock, rate); });
  }
  // The conjunction cannot fire before its latest-firing member may: jump to the largest of
  // the members' next candidates, then re-check (the scheduler asks again after every event).
  std::int64_t steps_until_next(const Clock& clock, const StepRate& rate) const override {
    std::int64_t steps = 1;
    for (const auto& t : triggers_) steps = std::max(steps, t->steps_until_next(clock, rate));
    return steps;
  }

 private:
  std::vector<TriggerPtr> triggers_;
};

class AnyOf final : public Trigger {
 public:
  explicit AnyOf(std::vector<TriggerPtr> t) : triggers_(std::move(t)) {}
  bool fires(const Clock& clock, const StepRate& rate) const override {
    return std::any_of(triggers_.begin(), triggers_.end(), [&](const TriggerPtr& t) { return t->fires(clock, rate); });
  }
  std::int64_t steps_until_next(const Clock& clock, const StepRate& rate) const override {
    std::int64_t steps = never;
    for (const auto& t : triggers_) steps = std::min(steps, t->steps_until_next(clock, rate));
    return steps;
  }

 private:
  std::vector<TriggerPtr> triggers_;
};

}  // namespace

TriggerPtr every_steps(std::int64_t n) { return std::make_unique<EverySteps>(n); }
TriggerPtr every_strain(double strain) { return std::make_unique<EveryStrain>(strain); }
TriggerPtr at_strains(std::vector<double> strains) { return std::make_unique<AtStrains>(std::move(strains)); }
TriggerPtr after_strain(double strain) { return std::make_unique<AfterStrain>(strain); }
TriggerPtr all_of(std::vector<TriggerPtr> triggers) { return std::make_unique<AllOf>(std::move(triggers)); }
TriggerPtr any_of(std::vector<TriggerPtr> triggers) { return std::make_unique<AnyOf>(std::move(triggers)); }

std::int64_t steps_to_strain(double strain, const Clock& clock, const StepRate& rate) {
  if (rate.strain_per_step <= 0.0) return Trigger::never;
  const auto steps =
      static_cast<std::int64_t>(std::ceil((strain - clock.strain) / rate.strain_per_step - step_tolerance));
  return std::max<std::int64_t>(steps, 0);
}

}  // namespace thicket
