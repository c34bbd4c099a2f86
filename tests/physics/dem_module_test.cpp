#include "thicket/physics/dem_module.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "test_systems.hpp"
#include "thicket/framework/simulation_error.hpp"
#include "thicket/physics/random_insertion_packer.hpp"
#include "thicket/physics/species_mix.hpp"

namespace thicket::physics {
namespace {

using testing::contact_only;

// A sheared bidisperse suspension at phi = 0.3 with random velocity fluctuations about the
// affine flow (zero total y momentum), contacts and optionally drag.
std::unique_ptr<DemModule> sheared_suspension(bool with_drag, std::uint64_t seed, double dt = 1e-3) {
  testing::ShearedState state = testing::sheared_state(seed);
  // The dashpot (also momentum-conserving) keeps the shear from heating a system without drag.
  std::vector<std::unique_ptr<ForceTerm>> terms = contact_only({1e3, 5.0});
  if (with_drag) terms.push_back(std::make_unique<StokesDrag>(1.0));
  DemOptions options;
  options.timestep = dt;
  return std::make_unique<DemModule>(std::move(state.particles), LeesEdwardsBox(state.box_size, 1.0), std::move(terms),
                                     options);
}

Vec3 peculiar_momentum(const DemModule& module) {
  const SimpleShearFlow flow = module.box().flow();
  const ParticleSystem& p = module.particles();
  Vec3 sum = Vec3::Zero();
  for (std::size_t k = 0; k < p.size(); ++k) sum += p.mass[k] * (p.velocity[k] - flow.velocity_at(p.position[k]));
  return sum;
}

TEST(DemModule, PeculiarMomentumIsConservedUnderShearAcrossTheBoundaries) {
  // With pair forces only (springs and dashpots), d/dt sum m (v - gdot y x_hat) = sum F - gdot P_y x_hat = 0 when the
  // total y momentum P_y is zero (it stays zero: pair forces conserve it and wrapping does not
  // change v_y). A Lees-Edwards wrap changes v_x and u_inf(x) by the same gdot Ly. The lab
  // momentum itself is NOT conserved: each crossing changes it by m gdot Ly.
  // Tolerance: rounding of ~3000 steps x 200 velocity updates of size ~1, ~1e-16 each.
  auto module = sheared_suspension(false, 4);
  const Vec3 initial = peculiar_momentum(*module);
  int crossings = 0;
  for (int block = 0; block < 30; ++block) {
    const std::vector<Vec3> before = module->wrapped_particles().position;
    module->advance(100);
    const std::vector<Vec3> after = module->wrapped_particles().position;
    for (std::size_t k = 0; k < before.size(); ++k) {
      crossings += std::abs(after[k].y() - before[k].y()) > 0.5 * module->box().size().y();
    }
    EXPECT_LT((peculiar_momentum(*module) - initial).norm(), 1e-10) << "after step " << module->clock().step;
  }
  EXPECT_GT(crossings, 10);  // the test exercised the boundary
  EXPECT_GT(module->neighbour_list()->builds(), 2);
}

TEST(DemModule, ListedContactsAreExactlyTheOverlappingPairsWhileShearing) {
  // The Verlet list with its rebuild rule must never miss a contact: compare with a
  // brute-force search over all pairs after every step.
  auto module = sheared_suspension(true, 5, 2e-3);
  for (int s = 0; s < 300; ++s) {
    module->advance(1);
    const SnapshotView& view = module->snapshot(Need::contacts | Need::positions);
    std::size_t overlapping = 0;
    for (std::size_t i = 0; i < view.positions().size(); ++i) {
      for (std::size_t j = i + 1; j < view.positions().size(); ++j) {
        const double touching = view.radii()[i] + view.radii()[j];
        overlapping += module->box().minimum_image(view.positions()[i], view.positions()[j]).branch.norm() < touching;
      }
    }
    ASSERT_EQ(view.contacts().size(), overlapping) << "step " << view.clock.step;
  }
  EXPECT_GT(module->neighbour_list()->builds(), 2);
}

TEST(DemModule, SnapshotsDoNotChangeTheTrajectory) {
  auto observed = sheared_suspension(true, 6);
  auto unobserved = sheared_suspension(true, 6);
  const Needs everything = Need::positions | Need::velocities | Need::contacts | Need::stress;
  for (int s = 0; s < 300; ++s) {
    observed->advance(1);
    (void)observed->snapshot(everything);
  }
  unobserved->advance(300);
  const ParticleSystem& a = observed->particles();
  const ParticleSystem& b = unobserved->particles();
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.position[k], b.position[k]) << "particle " << k;
    ASSERT_EQ(a.velocity[k], b.velocity[k]) << "particle " << k;
    ASSERT_EQ(a.angular_velocity[k], b.angular_velocity[k]) << "particle " << k;
  }
}

TEST(DemModule, SnapshotHoldsOnlyWhatWasAsked) {
  auto module = sheared_suspension(true, 7);
  const SnapshotView& positions_only = module->snapshot(Need::positions);
  EXPECT_EQ(positions_only.provided().bits(), Needs(Need::positions).bits());
  EXPECT_EQ(positions_only.positions().size(), 200u);
  EXPECT_EQ(positions_only.ids().size(), 200u);
  EXPECT_EQ(positions_only.radii().size(), 200u);
  EXPECT_EQ(positions_only.species().size(), 200u);
  // What was not asked for is refused by name, not handed out empty.
  EXPECT_THROW((void)positions_only.velocities(), UnrequestedSnapshotData);
  EXPECT_THROW((void)positions_only.contacts(), UnrequestedSnapshotData);
  try {
    (void)positions_only.stress();
    ADD_FAILURE() << "the stress was handed out";
  } catch (const UnrequestedSnapshotData& error) {
    EXPECT_EQ(error.need(), Need::stress);
    EXPECT_STREQ(error.what(), "snapshot: the stress was not requested (the observer's needs() lacks Need::stress)");
  }
  const SnapshotView& stress = module->snapshot(Need::stress);
  EXPECT_NO_THROW((void)stress.stress());
  EXPECT_THROW((void)stress.positions(), UnrequestedSnapshotData);
  const SnapshotView& moving = module->snapshot(Need::velocities);
  EXPECT_EQ(moving.velocities().size(), 200u);
  EXPECT_EQ(moving.angular_velocities().size(), 200u);
}

TEST(DemModule, TheModelComesFromItsTermsAndFlow) {
  auto module = sheared_suspension(true, 7);
  const ModelView& model = module->model();
  EXPECT_EQ(model.shear_rate, 1.0);
  EXPECT_EQ(model.shear_rate, module->shear_rate());
  EXPECT_EQ(model.force_terms, (std::vector<std::string>{"contact", "drag"}));  // in the order they are summed
  EXPECT_TRUE(model.has_force_term("drag"));
  EXPECT_FALSE(model.has_force_term("lubrication"));
  EXPECT_TRUE(model.hydrodynamic);  // the drag models the fluid
  ASSERT_TRUE(model.friction);      // the contact term's law, frictionless here
  EXPECT_FALSE(model.friction->frictional());
  EXPECT_EQ(&module->snapshot(Needs()).model(), &model);  // every snapshot points to it
  auto dry = sheared_suspension(false, 7);
  EXPECT_FALSE(dry->model().hydrodynamic);
  EXPECT_EQ(dry->model().force_terms, (std::vector<std::string>{"contact"}));
}

TEST(DemModule, ContactStressSignGivesPositiveViscosityAndPressure) {
  // Two spheres pressed together along the compressional axis of simple shear, n = (1,-1,0)/sqrt2,
  // as shear makes them: sigma^C = -(|r| k delta / V) n n, so sigma_xy = +|r| k delta / (2V) > 0
  // (positive shear viscosity) and p = -tr(sigma)/3 = |r| k delta / (3V) > 0. Also with the
  // pair across the y boundary, seen through the shifted image.
  const double k = 1e4;
  const double overlap = 0.05;
  const double distance = 1.0 - overlap;
  const Vec3 n = Vec3(1, -1, 0).normalized();
  const LeesEdwardsBox box(Vec3(10, 10, 10), 1.0, 2.6);
  const double expected_xy = distance * k * overlap / (2.0 * box.volume());
  const double expected_p = distance * k * overlap / (3.0 * box.volume());

  const Vec3 centre(5, 5, 5);
  const Vec3 i_inside = centre - 0.5 * distance * n;
  const Vec3 j_inside = centre + 0.5 * distance * n;
  // Across the bottom: j's image below the box is at i + distance n, i.e. y < 0.
  const Vec3 i_bottom(3.0, 0.2, 5.0);
  Vec3 j_top = i_bottom + distance * n;
  j_top.x() += box.offset();
  j_top.y() += box.size().y();
  ASSERT_GT(j_top.y(), 9.0);
  for (const auto& [x_i, x_j] : {std::pair{i_inside, j_inside}, std::pair{i_bottom, j_top}}) {
    const std::vector<ParticleSeed> seeds{{0, 1.0, x_i, Vec3::Zero(), Vec3::Zero()},
                                          {1, 1.0, x_j, Vec3::Zero(), Vec3::Zero()}};
    DemOptions options;
    options.timestep = 1e-5;
    DemModule module(make_particles(seeds, 1.0), box, contact_only({k, 0.0}), options);
    const SnapshotView& view = module.snapshot(Need::stress | Need::contacts);
    ASSERT_EQ(view.contacts().size(), 1u);
    EXPECT_NEAR(view.contacts()[0].overlap, overlap, 1e-12);
    EXPECT_NEAR(view.contacts()[0].normal_contact, k * overlap, 1e-8);
    EXPECT_TRUE(view.contacts()[0].branch.isApprox(distance * n, 1e-12));
    const Mat3& sigma = view.stress().contact;
    EXPECT_NEAR(sigma(0, 1), expected_xy, 1e-12);
    EXPECT_NEAR(sigma(1, 0), expected_xy, 1e-12);
    EXPECT_NEAR(-sigma.trace() / 3.0, expected_p, 1e-12);
    EXPECT_NEAR(sigma(2, 2), 0.0, 1e-15);
  }
}

TEST(DemModule, KineticStressIsMinusTheMomentumFluxOfTheFluctuations) {
  const LeesEdwardsBox box(Vec3(10, 10, 10), 2.0);
  const Vec3 x(5, 3, 5);
  const Vec3 fluctuation(0.3, -0.2, 0.1);
  const std::vector<ParticleSeed> seeds{{0, 1.0, x, box.flow().velocity_at(x) + fluctuation, Vec3::Zero()}};
  ParticleSystem particles = make_particles(seeds, 2.0);
  const double mass = particles.mass[0];
  const Mat3 expected = -mass * fluctuation * fluctuation.transpose() / box.volume();
  EXPECT_TRUE(kinetic_stress(particles, box).isApprox(expected, 1e-14));
}

TEST(DemModule, OverlapBeyondTheBoundStopsTheRunNamingStepParticlesAndParameter) {
  // Soft springs and a fast approach: the peak overlap v_rel sqrt(m_eff/k) = 1.6 d is far past
  // the 10% bound.
  std::vector<ParticleSeed> seeds = testing::head_on_pair(0.01, 5.0, Vec3(5, 5, 5));
  DemOptions options;
  options.timestep = 1e-3;
  DemModule module(make_particles(seeds, 1.0), LeesEdwardsBox(Vec3(10, 10, 10), 0.0), contact_only({10.0, 0.0}),
                   options);
  try {
    module.advance(1000);
    FAIL() << "no SimulationError";
  } catch (const SimulationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("step "), std::string::npos) << message;
    EXPECT_NE(message.find("strain"), std::string::npos) << message;
    EXPECT_NE(message.find("particles 0 and 1"), std::string::npos) << message;
    EXPECT_NE(message.find("forces.contact.stiffness"), std::string::npos) << message;
  }
}

TEST(DemModule, AParticleJumpingTooFarInOneStepIsABlowUp) {
  const std::vector<ParticleSeed> seeds{{7, 1.0, Vec3(5, 5, 5), Vec3(20, 0, 0), Vec3::Zero()}};
  DemOptions options;
  options.timestep = 0.01;  // moves 0.2 d per step relative to the (zero) flow
  try {
    DemModule module(make_particles(seeds, 1.0), LeesEdwardsBox(Vec3(10, 10, 10), 0.0), {}, options);
    FAIL() << "no SimulationError";
  } catch (const SimulationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("particle 7"), std::string::npos) << message;
    EXPECT_NE(message.find("integrator.timestep"), std::string::npos) << message;
  }
}

TEST(DemModule, SameInputSameTrajectory) {
  auto a = sheared_suspension(true, 8);
  auto b = sheared_suspension(true, 8);
  a->advance(200);
  b->advance(200);
  for (std::size_t k = 0; k < a->particles().size(); ++k) {
    ASSERT_EQ(a->particles().position[k], b->particles().position[k]);
  }
}

}  // namespace
}  // namespace thicket::physics
