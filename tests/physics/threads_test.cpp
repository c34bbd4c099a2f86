// Runs on several OpenMP threads: bitwise reproducible for a fixed count, and equal to the
// one-thread run to round-off.
#include <cmath>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "scene_fixture.hpp"
#include "thicket/physics/dem_module.hpp"
#include "thicket/physics/dem_scene.hpp"

namespace thicket::physics {
namespace {

class Threads : public SceneFixture {
 protected:
  // 1500 spheres at phi 0.5 with friction, lubrication and drag: ~4000 listed pairs and 1500
  // particles, above the thresholds where the pair and particle loops go parallel.
  std::unique_ptr<DemModule> sheared(int threads) {
    return make_dem_module(scene("seed: 4\nrun: {steps: 1}\nparticles: {count: 1500}\nvolume_fraction: 0.5\n"
                                 "forces: {contact: {stiffness: 1.0e4, friction: 0.5}, drag: {}, "
                                 "lubrication: {gap_min: 0.01}}\n"
                                 "integrator: {timestep: 2.0e-4, threads: " +
                                 std::to_string(threads) + "}\n"));
  }
};

TEST_F(Threads, SameCountSameBitsAndOneThreadAgreesToRoundOff) {
  auto one = sheared(1);
  auto two = sheared(2);
  auto again = sheared(2);
  ASSERT_GE(one->neighbour_list()->pairs().size(), min_pairs_per_parallel_loop);
  for (auto* module : {one.get(), two.get(), again.get()}) module->advance(300);
  const ParticleSystem a = one->wrapped_particles();
  const ParticleSystem b = two->wrapped_particles();
  const ParticleSystem c = again->wrapped_particles();
  double velocity_difference = 0.0;
  double largest_velocity = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(b.position[k], c.position[k]) << k;
    ASSERT_EQ(b.velocity[k], c.velocity[k]) << k;
    ASSERT_EQ(b.angular_velocity[k], c.angular_velocity[k]) << k;
    velocity_difference = std::max(velocity_difference, (a.velocity[k] - b.velocity[k]).norm());
    largest_velocity = std::max(largest_velocity, a.velocity[k].norm());
  }
  // Another thread count sums the pair forces of a particle in another order: ~1e-16
  // relative per step, grown by the dynamics over 300 steps. A lost or doubled pair force
  // would change a velocity by F dt / m ~ 1e-2 here.
  EXPECT_LT(velocity_difference, 1e-9 * largest_velocity);
  EXPECT_GT(velocity_difference, 0.0);  // the two really summed differently (the test exercises threads)
}

}  // namespace
}  // namespace thicket::physics
