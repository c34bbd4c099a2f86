#include "thicket/physics/adaptive_timestep.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

#include "scene_fixture.hpp"
#include "thicket/framework/simulation_error.hpp"
#include "thicket/physics/dem_module.hpp"

namespace thicket::physics {
namespace {

Clock at_step(std::int64_t step) { return Clock{step, 0.0, 0.0}; }

TEST(AdaptiveTimestep, HalvesUntilTheMotionIsBackUnderTheTarget) {
  AdaptiveTimestep adaptive({.ceiling = 1e-3});
  EXPECT_FALSE(adaptive.update(0.01, at_step(1)));  // at the target: kept
  // 0.05 of a diameter per step: three halvings bring it to 0.00625 <= 0.01.
  EXPECT_TRUE(adaptive.update(0.05, at_step(2)));
  EXPECT_DOUBLE_EQ(adaptive.timestep(), 1e-3 / 8);
  ASSERT_EQ(adaptive.changes().size(), 1u);
  EXPECT_EQ(adaptive.changes()[0].clock.step, 2);
  EXPECT_DOUBLE_EQ(adaptive.changes()[0].from, 1e-3);
  EXPECT_DOUBLE_EQ(adaptive.changes()[0].to, 1e-3 / 8);
  EXPECT_DOUBLE_EQ(adaptive.changes()[0].step_fraction, 0.05);
}

TEST(AdaptiveTimestep, DoublesBackOnlyWithHeadroomAndNotTooOften) {
  AdaptiveTimestep adaptive({.ceiling = 1e-3});
  ASSERT_TRUE(adaptive.update(0.015, at_step(10)));  // one halving
  // Doubling 0.004 would give 0.008 > half the target: kept.
  EXPECT_FALSE(adaptive.update(0.004, at_step(200)));
  // 0.002 doubles to 0.004 <= 0.005, but only 99 steps after the last change: kept.
  EXPECT_FALSE(adaptive.update(0.002, at_step(109)));
  EXPECT_TRUE(adaptive.update(0.002, at_step(110)));
  EXPECT_DOUBLE_EQ(adaptive.timestep(), 1e-3);
  // Never above the ceiling.
  EXPECT_FALSE(adaptive.update(0.0, at_step(1000)));
  EXPECT_DOUBLE_EQ(adaptive.timestep(), 1e-3);
}

TEST(AdaptiveTimestep, StopsAtTheFloorAndIgnoresANonFiniteState) {
  AdaptiveTimestep adaptive({.ceiling = 1.0, .max_halvings = 4});
  EXPECT_FALSE(adaptive.update(std::numeric_limits<double>::quiet_NaN(), at_step(1)));
  EXPECT_TRUE(adaptive.update(1e9, at_step(2)));
  EXPECT_DOUBLE_EQ(adaptive.timestep(), 1.0 / 16);
  EXPECT_FALSE(adaptive.update(1e9, at_step(3)));  // the guard takes it from here
}

class AdaptiveScene : public SceneFixture {
 protected:
  std::unique_ptr<PhysicsModule> module(const std::string& yaml) { return registry_.make_physics(scene(yaml)); }
};

// One sphere in free flight across a fast shear: its lab velocity is constant, so its motion
// relative to the flow, |v - gdot y x_hat|, grows as it crosses the gradient (from 100 to
// ~520 here). A second sphere sits far away, so the pair term is there but never acts.
std::string free_flight_scene(const std::string& integrator) {
  return "seed: 1\n"
         "box: {size: [20, 20, 20]}\n"
         "particles:\n"
         "  explicit:\n"
         "    - {position: [5, 1, 5], diameter: 1, velocity: [30, 100, 0]}\n"
         "    - {position: [15, 10, 15], diameter: 1, velocity: [300, 0, 0]}\n"
         "flow: {shear_rate: 30}\n"
         "forces: {contact: {stiffness: 1.0e4}}\n"
         "integrator: " + integrator + "\n"
         "run: {steps: 1}\n";
}

TEST_F(AdaptiveScene, AFlightThatOutrunsAFixedStepCompletesWithAuto) {
  // The auto step is t_c/50 = 3.2e-4: the motion 100 x 3.2e-4 = 0.032 d per step at the start
  // is within the guard's 0.1 d, but at |v - u| > 312 (after dy ~ 9.8) it is not.
  auto fixed = module(free_flight_scene("{adapt: false}"));
  const double dt = fixed->timestep();
  EXPECT_NEAR(dt, std::numbers::pi * std::sqrt(0.5 * std::numbers::pi / 6.0 / 1e4) / 50.0, 1e-12);
  const auto flight_steps = static_cast<std::int64_t>(0.17 / dt);
  try {
    fixed->advance(flight_steps);
    ADD_FAILURE() << "the fixed step ran through";
  } catch (const SimulationError& error) {
    EXPECT_NE(std::string(error.what()).find("particle 0 moved"), std::string::npos) << error.what();
  }

  // auto: the same flight to t = 0.17 (y from 1 to 18), every step within the target.
  auto adaptive = module(free_flight_scene("{timestep: auto}"));
  auto& dem = dynamic_cast<DemModule&>(*adaptive);
  EXPECT_LT(dem.timestep(), dt);  // 100 x dt is above 0.01 d: shrunk before the first step
  std::int64_t steps = 0;
  while (dem.clock().time < 0.17) steps += dem.advance(std::max<std::int64_t>(1, static_cast<std::int64_t>((0.17 - dem.clock().time) / dem.timestep())));
  const double t = dem.clock().time;
  EXPECT_EQ(dem.clock().step, steps);
  // Free flight is exact in velocity Verlet: x = x0 + v t to round-off, whatever the steps.
  const ParticleSystem& state = dem.particles();
  EXPECT_NEAR(state.position[0].y(), 1.0 + 100.0 * t, 1e-9);
  EXPECT_NEAR(state.position[0].x(), 5.0 + 30.0 * t, 1e-9);
  EXPECT_DOUBLE_EQ(state.velocity[0].x(), 30.0);
  // The motion at the end, |30 - 30 y| ~ 520 with y ~ 18: the step must be <= 0.01/520 d.
  const double relative = std::hypot(30.0 - 30.0 * state.position[0].y(), 100.0);
  EXPECT_LE(relative * dem.timestep(), 0.01);
  EXPECT_GE(dem.timestep(), dt / 1024.0);
  const auto changes = dem.timestep_changes();
  ASSERT_GE(changes.size(), 4u);
  for (const TimestepChange& change : changes) EXPECT_LT(change.to, change.from);  // only shrinking here
}

TEST_F(AdaptiveScene, AHotStartCoolsByDragAndTheStepGrowsBack) {
  // A sphere launched at 50 along z (no flow) in a viscous fluid: v = 50 exp(-t/tau), tau = m/(3 pi eta d).
  // The step starts below the auto step and doubles back as the sphere slows. The drag at
  // half-step velocities decays by 1 - dt/tau + O(dt/tau)^2 a step instead of exp(-dt/tau):
  // |ln(v/v_exact)| <= sum (dt/tau)^2/2 <= (dt_max/tau)/2 (t/tau), 0.03 at t = 6 tau with the
  // ceiling 0.01 tau (safety 0.1), and 10% more for the higher orders.
  const std::string yaml =
      "seed: 1\n"
      "box: {size: [10, 10, 10]}\n"
      "particles:\n"
      "  explicit:\n"
      "    - {position: [5, 5, 5], diameter: 1, velocity: [0, 0, 50]}\n"
      "flow: {shear_rate: 0}\n"
      "forces: {drag: {}}\n"
      "integrator: {safety: 0.1}\n"
      "run: {steps: 1}\n";
  auto physics = module(yaml);
  auto& dem = dynamic_cast<DemModule&>(*physics);
  const double mass = std::numbers::pi / 6.0;
  const double tau = mass / (3.0 * std::numbers::pi);
  const double ceiling = 0.01 * tau;  // the auto step: safety x 0.1 tau_drag
  EXPECT_LT(dem.timestep(), ceiling);
  while (dem.clock().time < 6.0 * tau) (void)dem.advance(1000);
  EXPECT_DOUBLE_EQ(dem.timestep(), ceiling);  // back at the auto step
  const double v = dem.particles().velocity[0].z();
  const double t = dem.clock().time;
  EXPECT_NEAR(std::log(v / (50.0 * std::exp(-t / tau))), 0.0, 1.1 * 0.5 * (ceiling / tau) * (t / tau));
  bool grew = false;
  for (const TimestepChange& change : dem.timestep_changes()) grew = grew || change.to > change.from;
  EXPECT_TRUE(grew);
}

}  // namespace
}  // namespace thicket::physics
