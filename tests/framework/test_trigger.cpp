#include "thicket/framework/trigger.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace thicket {
namespace {

// Walks a clock forward the way the scheduler does (jumping to each trigger's next candidate)
// and records the steps at which the trigger fires.
std::vector<std::int64_t> firing_steps(const Trigger& trigger, StepRate rate, std::int64_t end_step) {
  std::vector<std::int64_t> steps;
  Clock clock;
  while (clock.step < end_step) {
    const std::int64_t n = std::min(trigger.steps_until_next(clock, rate), end_step - clock.step);
    EXPECT_GE(n, 1);
    clock.step += n;
    clock.time = static_cast<double>(clock.step) * rate.timestep;
    clock.strain = static_cast<double>(clock.step) * rate.strain_per_step;
    if (trigger.fires(clock, rate)) steps.push_back(clock.step);
  }
  return steps;
}

// The same, stepping one step at a time: the reference the jumping walk must reproduce.
std::vector<std::int64_t> firing_steps_one_by_one(const Trigger& trigger, StepRate rate, std::int64_t end_step) {
  std::vector<std::int64_t> steps;
  Clock clock;
  for (std::int64_t s = 1; s <= end_step; ++s) {
    clock.step = s;
    clock.strain = static_cast<double>(s) * rate.strain_per_step;
    if (trigger.fires(clock, rate)) steps.push_back(s);
  }
  return steps;
}

const StepRate rate{1e-3, 1e-3};  // strain 0.001 per step

TEST(Trigger, EveryStepsFiresAtMultiples) {
  EXPECT_EQ(firing_steps(*every_steps(4), rate, 13), (std::vector<std::int64_t>{4, 8, 12}));
}

TEST(Trigger, EveryStrainFiresOnTheStepReachingEachMultiple) {
  // 0.1 strain at 0.001 per step is exactly 100 steps, despite 0.1 not being exact in binary.
  EXPECT_EQ(firing_steps(*every_strain(0.1), rate, 350), (std::vector<std::int64_t>{100, 200, 300}));
  // A strain interval that is not a whole number of steps: the first step on or after it.
  const StepRate odd{1.0, 0.3};
  EXPECT_EQ(firing_steps(*every_strain(1.0), odd, 10), (std::vector<std::int64_t>{4, 7, 10}));
}

TEST(Trigger, AtStrainsFiresOncePerListedStrain) {
  EXPECT_EQ(firing_steps(*at_strains({0.25, 0.05}), rate, 400), (std::vector<std::int64_t>{50, 250}));
}

TEST(Trigger, AfterCombinedWithEverySkipsTheWarmUp) {
  std::vector<TriggerPtr> parts;
  parts.push_back(every_strain(0.1));
  parts.push_back(after_strain(0.25));
  const TriggerPtr trigger = all_of(std::move(parts));
  EXPECT_EQ(firing_steps(*trigger, rate, 500), (std::vector<std::int64_t>{300, 400, 500}));
}

TEST(Trigger, JumpingWalkMatchesStepByStepForCombinations) {
  std::vector<TriggerPtr> any;
  any.push_back(every_steps(7));
  any.push_back(at_strains({0.013, 0.05}));
  std::vector<TriggerPtr> both;
  both.push_back(any_of(std::move(any)));
  both.push_back(after_strain(0.02));
  const TriggerPtr trigger = all_of(std::move(both));
  const auto jumping = firing_steps(*trigger, rate, 100);
  EXPECT_EQ(jumping, firing_steps_one_by_one(*trigger, rate, 100));
  EXPECT_FALSE(jumping.empty());
  EXPECT_EQ(jumping.front(), 21);  // first multiple of 7 at or after step 20
}

TEST(Trigger, StrainTriggersNeverFireWithoutFlow) {
  const StepRate still{1e-3, 0.0};
  EXPECT_EQ(every_strain(0.1)->steps_until_next(Clock{}, still), Trigger::never);
  EXPECT_EQ(steps_to_strain(1.0, Clock{}, still), Trigger::never);
}

TEST(Trigger, StepsToStrainUsesToleranceNotTruncation) {
  EXPECT_EQ(steps_to_strain(0.3, Clock{}, StepRate{0.1, 0.1}), 3);
  EXPECT_EQ(steps_to_strain(0.35, Clock{}, StepRate{0.1, 0.1}), 4);
}

}  // namespace
}  // namespace thicket
