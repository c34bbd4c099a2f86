// The step's first kick and drift in one pass over the particles (VelocityVerlet::kick_and_drift),
// and its last kick with the blow-up guard's measure (kick_and_measure), against the separate
// passes they replace, bitwise, at one and two threads.
#include "thicket/physics/velocity_verlet.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "test_systems.hpp"
#include "thicket/physics/blow_up_guard.hpp"
#include "thicket/physics/neighbour_list.hpp"

namespace thicket::physics {
namespace {

// Random particles with random forces and torques, more than one thread's minimum share.
ParticleSystem random_particles(std::size_t count) {
  std::mt19937_64 engine(7);
  std::vector<ParticleSeed> seeds;
  for (std::size_t k = 0; k < count; ++k) {
    const auto r = [&] { return testing::unit_random(engine); };
    seeds.push_back({k, r() < 0.5 ? 1.0 : 1.4, Vec3(10 * r(), 10 * r(), 10 * r()), Vec3(r() - 0.5, r() - 0.5, r()),
                     Vec3(r(), r() - 0.5, r())});
  }
  ParticleSystem particles = make_particles(seeds, 0.7);
  for (std::size_t k = 0; k < count; ++k) {
    particles.force[k] = Vec3(testing::unit_random(engine) - 0.5, testing::unit_random(engine), 3.0);
    particles.torque[k] = Vec3(0.1, testing::unit_random(engine) - 0.5, -0.2);
  }
  return particles;
}

TEST(VelocityVerlet, OnePassKickAndDriftIsBitwiseTheSeparatePasses) {
  for (const int threads : {1, 2}) {
    const double dt = 3.7e-3;
    const double gdot = 1.3;
    const VelocityVerlet integrator(dt, threads);
    ParticleSystem separate = random_particles(3000);
    ParticleSystem fused = separate;
    LeesEdwardsBox box_separate(Vec3(10, 10, 10), gdot);
    LeesEdwardsBox box_fused(Vec3(10, 10, 10), gdot);
    NeighbourList list_separate(0.0, 0.15, threads);
    NeighbourList list_fused(0.0, 0.15, threads);
    for (NeighbourList* list : {&list_separate, &list_fused}) {
      list->build(separate.position, separate.radius, box_separate);
    }

    integrator.kick(separate);
    list_separate.add_displacements(separate.position, separate.velocity, gdot, dt);
    integrator.drift(separate, box_separate);

    Vec3* displacement = list_fused.displacements();
    const Vec3* position = fused.position.data();
    const Vec3* velocity = fused.velocity.data();
    list_fused.record_largest(integrator.kick_and_drift(fused, box_fused, [=](std::size_t k) {
      return NeighbourList::displace(displacement[k], position[k], velocity[k], gdot, dt);
    }));

    EXPECT_EQ(fused.position, separate.position) << threads << " threads";
    EXPECT_EQ(fused.velocity, separate.velocity) << threads << " threads";
    EXPECT_EQ(fused.angular_velocity, separate.angular_velocity) << threads << " threads";
    EXPECT_EQ(list_fused.largest_displacement(), list_separate.largest_displacement()) << threads << " threads";
    EXPECT_GT(list_fused.largest_displacement(), 0.0);
    EXPECT_EQ(box_fused.travelled_shift(), box_separate.travelled_shift());
  }
}

TEST(VelocityVerlet, LastKickWithTheGuardsMeasureIsBitwiseTheSeparatePasses) {
  for (const int threads : {1, 2}) {
    const double dt = 3.7e-3;
    const SimpleShearFlow flow{1.3};
    const VelocityVerlet integrator(dt, threads);
    ParticleSystem separate = random_particles(3000);
    ParticleSystem fused = separate;

    integrator.kick(separate);
    const double expected = largest_step_fraction(separate, flow, dt, threads);

    const Vec3* position = fused.position.data();
    const Vec3* velocity = fused.velocity.data();
    const Vec3* angular_velocity = fused.angular_velocity.data();
    const double* radius = fused.radius.data();
    const auto measure = [=](std::size_t k) {
      return step_fraction_sq_or_nan(position[k], velocity[k], angular_velocity[k], radius[k], flow.shear_rate, dt * dt);
    };
    const double measured = std::sqrt(integrator.kick_and_measure(fused, fused.force, fused.torque, measure));

    EXPECT_EQ(fused.velocity, separate.velocity) << threads << " threads";
    EXPECT_EQ(fused.angular_velocity, separate.angular_velocity) << threads << " threads";
    EXPECT_EQ(measured, expected) << threads << " threads";
    EXPECT_GT(measured, 0.0);

    // One non-finite angular velocity anywhere makes the measure NaN (the guard's cue to search).
    fused.angular_velocity[1234].y() = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(std::isnan(integrator.kick_and_measure(fused, fused.force, fused.torque, measure)));
    EXPECT_TRUE(std::isnan(largest_step_fraction(fused, flow, dt, threads)));
  }
}

}  // namespace
}  // namespace thicket::physics
