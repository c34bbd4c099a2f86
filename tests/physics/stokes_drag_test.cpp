#include "thicket/physics/stokes_drag.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "test_systems.hpp"

namespace thicket::physics {
namespace {

std::vector<std::unique_ptr<ForceTerm>> drag_only(double viscosity) {
  std::vector<std::unique_ptr<ForceTerm>> terms;
  terms.push_back(std::make_unique<StokesDrag>(viscosity));
  return terms;
}

TEST(StokesDrag, LoneSphereRelaxesToTheFlowWithTheStokesTime) {
  // m dv/dt = -3 pi eta d (v - u_inf): v - u_inf decays as exp(-t/tau), tau = m/(3 pi eta d);
  // the spin decays to omega_inf with I/(pi eta d^3). With the drag evaluated at half-step
  // velocities the scheme decays by (1 - dt/tau) per step, so the ratio to the exponential is
  // off by O(dt/tau) = 1e-3 here: tolerance 2e-3 on exp(-t/tau).
  const double gdot = 1.0;
  const double eta = 2.0;
  const double d = 1.0;
  const double mass = std::numbers::pi / 6.0;  // rho = 1
  const double tau = mass / (3.0 * std::numbers::pi * eta * d);
  const double tau_spin = 0.4 * mass * 0.25 / (std::numbers::pi * eta * d * d * d);
  const std::vector<ParticleSeed> seeds{ParticleSeed{0, d, Vec3(5.0, 6.0, 5.0), Vec3::Zero(), Vec3(0, 0, 1.0)}};
  DemOptions options;
  options.timestep = 1e-3 * tau_spin;
  DemModule module(make_particles(seeds, 1.0), LeesEdwardsBox(Vec3(10, 10, 10), gdot), drag_only(eta), options);
  EXPECT_EQ(module.neighbour_list(), nullptr);  // no pair term, no neighbour list

  const double u = gdot * 6.0;
  const double omega_inf = -0.5 * gdot;
  for (int sample = 1; sample <= 30; ++sample) {
    module.advance(100);
    const double t = module.clock().time;
    const ParticleSystem state = module.particles();
    const Vec3& v = state.velocity[0];
    const Vec3& omega = state.angular_velocity[0];
    EXPECT_NEAR((u - v.x()) / u, std::exp(-t / tau), 2e-3 * tau_spin / tau) << "t = " << t;
    EXPECT_NEAR((omega.z() - omega_inf) / (1.0 - omega_inf), std::exp(-t / tau_spin), 2e-3) << "t = " << t;
    EXPECT_EQ(v.y(), 0.0);
  }
}

TEST(StokesDrag, StressIsTheEinsteinStressletPlusTheSolvent) {
  // (1/V) sum (20/3) pi eta a^3 E_inf = 5 phi eta E_inf: sigma_xy = 2.5 phi eta gdot; the
  // solvent adds eta gdot. Exact up to rounding.
  const double gdot = 0.8;
  const double eta = 1.5;
  std::vector<ParticleSeed> seeds;
  for (std::uint64_t k = 0; k < 5; ++k) {
    seeds.push_back({k, k % 2 ? 1.0 : 1.4, Vec3(1.0 + 1.5 * static_cast<double>(k), 3, 3), Vec3::Zero(), Vec3::Zero()});
  }
  DemOptions options;
  options.timestep = 1e-4;
  options.fluid_viscosity = eta;
  const LeesEdwardsBox box(Vec3(9, 8, 7), gdot);
  DemModule module(make_particles(seeds, 1.0), box, drag_only(eta), options);
  double solid = 0.0;
  for (const auto& s : seeds) solid += std::numbers::pi / 6.0 * std::pow(s.diameter, 3);
  const double phi = solid / box.volume();
  const StressParts& stress = module.snapshot(Need::stress).stress();
  EXPECT_NEAR(stress.stresslet(0, 1), 2.5 * phi * eta * gdot, 1e-14);
  EXPECT_NEAR(stress.stresslet(1, 0), 2.5 * phi * eta * gdot, 1e-14);
  EXPECT_NEAR(stress.solvent(0, 1), eta * gdot, 1e-14);
  EXPECT_NEAR(stress.stresslet.trace(), 0.0, 1e-14);
  EXPECT_EQ(stress.contact, Mat3::Zero());
}

}  // namespace
}  // namespace thicket::physics
