#include "thicket/physics/timestep_rule.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace thicket::physics {
namespace {

TEST(TimestepRule, AutoIsTheSmallestFractionOfTheModelsTimescales) {
  TimescaleInputs inputs;
  inputs.smallest_mass = std::numbers::pi / 6.0 * 0.1;  // d = 1, rho = 0.1
  inputs.smallest_diameter = 1.0;
  inputs.contact_stiffness = 1e4;
  inputs.drag_viscosity = 1.0;
  inputs.shear_rate = 1.0;
  const std::vector<Timescale> scales = model_timescales(inputs);
  const double t_c = std::numbers::pi * std::sqrt(0.5 * inputs.smallest_mass / 1e4);
  const double tau = inputs.smallest_mass / (3.0 * std::numbers::pi);
  ASSERT_EQ(scales.size(), 2u);
  EXPECT_NEAR(scales[0].value, t_c, 1e-15);
  EXPECT_NEAR(scales[1].value, tau, 1e-15);

  const TimestepChoice automatic = choose_timestep(scales, std::nullopt, 0.5);
  EXPECT_TRUE(automatic.automatic);
  EXPECT_NEAR(automatic.timestep, 0.5 * std::min(t_c / 50.0, 0.1 * tau), 1e-15);
  EXPECT_EQ(automatic.limiting_scale, scales[0].name);  // t_c/50 = 2.3e-5 < 0.1 tau = 5.6e-4
  ASSERT_TRUE(automatic.stable_limit.has_value());
  EXPECT_NEAR(*automatic.stable_limit, t_c / 10.0, 1e-15);

  const TimestepChoice fixed = choose_timestep(scales, 1e-3, 1.0);
  EXPECT_FALSE(fixed.automatic);
  EXPECT_EQ(fixed.timestep, 1e-3);
}

TEST(TimestepRule, DragAloneLimitsAtTwiceItsTime) {
  TimescaleInputs inputs;
  inputs.smallest_mass = 1.0;
  inputs.smallest_diameter = 1.0;
  inputs.drag_viscosity = 2.0;
  const TimestepChoice choice = choose_timestep(model_timescales(inputs), std::nullopt, 1.0);
  const double tau = 1.0 / (6.0 * std::numbers::pi);
  EXPECT_NEAR(choice.timestep, 0.1 * tau, 1e-15);
  EXPECT_NEAR(*choice.stable_limit, 2.0 * tau, 1e-15);
}

TEST(TimestepRule, WithoutForcesTheFlowTimeSetsTheStepAndNothingLimitsIt) {
  TimescaleInputs inputs;
  inputs.smallest_mass = 1.0;
  inputs.smallest_diameter = 1.0;
  inputs.shear_rate = 4.0;
  const TimestepChoice choice = choose_timestep(model_timescales(inputs), std::nullopt, 1.0);
  EXPECT_NEAR(choice.timestep, 1e-3 / 4.0, 1e-18);
  EXPECT_FALSE(choice.stable_limit.has_value());
}

}  // namespace
}  // namespace thicket::physics
