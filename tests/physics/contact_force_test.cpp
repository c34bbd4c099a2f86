#include "thicket/physics/contact_force.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "test_systems.hpp"
#include "thicket/physics/lubrication_force.hpp"

namespace thicket::physics {
namespace {

using testing::contact_only;
using testing::head_on_pair;
using testing::total_momentum;

constexpr double stiffness = 1e4;
const double sphere_mass = std::numbers::pi / 6.0;  // d = 1, rho = 1
const double reduced_mass = 0.5 * sphere_mass;
const double contact_time = std::numbers::pi * std::sqrt(reduced_mass / stiffness);

struct CollisionResult {
  double duration = 0.0;
  double relative_speed_after = 0.0;
  Vec3 momentum_before = Vec3::Zero();
  Vec3 momentum_after = Vec3::Zero();
};

// Two spheres, no flow and no drag, from just apart until they separate again.
CollisionResult collide(double v1, double v2, double damping, double dt) {
  std::vector<ParticleSeed> seeds = head_on_pair(1e-3, 0.0, Vec3(5, 5, 5));
  seeds[0].velocity = Vec3(v1, 0, 0);
  seeds[1].velocity = Vec3(v2, 0, 0);
  DemOptions options;
  options.timestep = dt;
  DemModule module(make_particles(seeds, 1.0), LeesEdwardsBox(Vec3(10, 10, 10), 0.0),
                   contact_only({stiffness, damping}), options);
  CollisionResult result;
  result.momentum_before = total_momentum(module.particles());
  std::int64_t touching_steps = 0;
  bool touched = false;
  for (int s = 0; s < 100000; ++s) {
    module.advance(1);
    const bool touching = !module.snapshot(Need::contacts).contacts().empty();
    touching_steps += touching ? 1 : 0;
    touched = touched || touching;
    if (touched && !touching) break;
  }
  result.duration = static_cast<double>(touching_steps) * dt;
  result.momentum_after = total_momentum(module.particles());
  const std::vector<Vec3> v = module.particles().velocity;
  result.relative_speed_after = v[1].x() - v[0].x();
  return result;
}

TEST(ContactForce, HeadOnCollisionLastsTheHookeanHalfPeriod) {
  // t_c = pi sqrt(m_eff/k_n); the contact is seen at the sampled steps, so the measured
  // duration is within one step of it (Verlet's period error, O((omega dt)^2) ~ 1e-5 here, is
  // far below a step).
  const double dt = contact_time / 200.0;
  const CollisionResult result = collide(0.1, -0.1, 0.0, dt);
  EXPECT_NEAR(result.duration, contact_time, dt);
}

TEST(ContactForce, CollisionConservesMomentumToRoundOff) {
  // Forces are applied as f and exactly -f on equal masses: the total changes only by the
  // rounding of the velocity updates, a few ulps of |v| ~ 0.15 per step over ~220 steps.
  const double dt = contact_time / 200.0;
  const CollisionResult result = collide(0.15, -0.05, 0.0, dt);
  EXPECT_NEAR((result.momentum_after - result.momentum_before).norm(), 0.0, 1e-13);
  EXPECT_GT(std::abs(result.relative_speed_after), 0.0);
}

TEST(ContactForce, UndampedCollisionIsElasticAndDashpotGivesTheLinearRestitution) {
  // Linear spring-dashpot (e.g. Schaefer, Dippel & Wolf 1996): zeta = gamma/(2 sqrt(m_eff k)),
  // e = exp(-pi zeta / sqrt(1 - zeta^2)), contact until the overlap returns to zero.
  // The force switches on between samples and the dashpot sees half-step velocities, both
  // O(omega dt) = pi/1000 effects: tolerance 1% on e.
  const double dt = contact_time / 1000.0;
  const CollisionResult elastic = collide(0.1, -0.1, 0.0, dt);
  EXPECT_NEAR(elastic.relative_speed_after / 0.2, 1.0, 1e-2);

  const double zeta = 0.2;
  const double damping = 2.0 * zeta * std::sqrt(reduced_mass * stiffness);
  const CollisionResult damped = collide(0.1, -0.1, damping, dt);
  const double restitution = std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR(damped.relative_speed_after / 0.2, restitution, 1e-2);
  EXPECT_NEAR(damped.duration, contact_time / std::sqrt(1.0 - zeta * zeta), 2.0 * dt);
}

// A head-on collision of a sphere d = 1 with one of d_j (rho 1), from 1e-3 apart at 0.1 each,
// until they separate, at dt = t_0/steps with t_0 = pi sqrt(m_eff/k_n) (the undamped contact
// time of that pair). The restitution is the ratio of the relative speeds after and before.
struct Rebound {
  double restitution = 0.0;
  double m_eff = 0.0;    // of the pair
  double omega_dt = 0.0;  // sqrt(k_n/m_eff) dt = pi/steps
};

Rebound rebound(const ContactParameters& parameters, double d_j, double steps = 1000.0) {
  std::vector<ParticleSeed> seeds{
      ParticleSeed{0, 1.0, Vec3(4.0, 5, 5), Vec3(0.1, 0, 0), Vec3::Zero()},
      ParticleSeed{1, d_j, Vec3(4.0 + 0.5 * (1.0 + d_j) + 1e-3, 5, 5), Vec3(-0.1, 0, 0), Vec3::Zero()}};
  ParticleSystem particles = make_particles(seeds, 1.0);
  Rebound result;
  result.m_eff = particles.mass[0] * particles.mass[1] / (particles.mass[0] + particles.mass[1]);
  result.omega_dt = std::numbers::pi / steps;
  DemOptions options;
  options.timestep = std::numbers::pi * std::sqrt(result.m_eff / parameters.stiffness) / steps;
  DemModule module(std::move(particles), LeesEdwardsBox(Vec3(10, 10, 10), 0.0), contact_only(parameters), options);
  bool touched = false;
  for (int s = 0; s < 100000; ++s) {
    module.advance(1);
    const bool touching = !module.snapshot(Need::contacts).contacts().empty();
    touched = touched || touching;
    if (touched && !touching) break;
  }
  const std::vector<Vec3>& v = module.particles().velocity;
  result.restitution = (v[1].x() - v[0].x()) / 0.2;
  return result;
}

// e = exp(-pi zeta/sqrt(1 - zeta^2)) of a linear spring-dashpot, 0 from zeta = 1 on.
double linear_restitution(double zeta) {
  return zeta < 1.0 ? std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta)) : 0.0;
}

// The tolerance of the measured e in the two tests below, at dt = t_0/1000. The force switches
// on and off between steps, and the dashpot sees half-step velocities, so at the first and the
// last step of the contact the dashpot acts over a whole step where it should over a fraction of
// one: an error in e of O(gamma_n dt/m_eff) = O(2 zeta omega dt), first order in dt, of either
// sign with the phase of the step grid (Verlet's own error is O((omega dt)^2), 1e-5 here).
// Tolerance omega dt = pi/1000 = 3.1e-3 (zeta < 0.8); measured |error| <= 5.9e-4 (restitution)
// and 7.1e-4 (damping per mass) over these cases at dt = t_0/1000, <= 2.2e-3 at t_0/250 and
// <= 2.0e-4 at t_0/2000.
TEST(ContactForce, ARestitutionGivesEveryPairThatRestitutionWhateverItsMassesAndStiffness) {
  // gamma_n = 2 zeta sqrt(m_eff k_n) per pair, zeta from e: equal spheres (m_eff = m_1/2) and
  // unequal ones (d = 1 and 1.4, m_2 = 2.744 m_1, so m_eff = 0.733 m_1) and two stiffnesses give
  // the same e.
  for (const double d_j : {1.0, 1.4}) {
    for (const double e : {0.1, 0.5, 0.9}) {
      for (const double k : {1e4, 1e6}) {
        ContactParameters parameters;
        parameters.stiffness = k;
        parameters.damping_ratio = damping_ratio_of_restitution(e);
        const Rebound measured = rebound(parameters, d_j);
        EXPECT_NEAR(measured.restitution, e, measured.omega_dt) << "d_j " << d_j << ", e " << e << ", k_n " << k;
      }
    }
  }
  EXPECT_DOUBLE_EQ(damping_ratio_of_restitution(0.0), 1.0);  // critical: no rebound
  EXPECT_THROW((void)damping_ratio_of_restitution(1.0), std::invalid_argument);
}

TEST(ContactForce, ADampingPerMassGivesEachPairTheRestitutionOfItsOwnDampingRatio) {
  // LAMMPS gran/hooke's gamma_n: gamma_n = g m_eff, so zeta = g sqrt(m_eff/k_n)/2 differs between
  // pairs (the 1 : 1.4 pair's m_eff is 1.47 times the 1 : 1 pair's, its zeta 1.21 times) and
  // with k_n; each pair rebounds with the e of its own zeta (tolerance: above).
  for (const double k : {1e4, 1e6}) {
    for (const double g : {40.0, 100.0, 250.0}) {
      ContactParameters parameters;
      parameters.stiffness = k;
      parameters.damping_per_mass = g;
      const Rebound equal = rebound(parameters, 1.0);
      const Rebound unequal = rebound(parameters, 1.4);
      for (const Rebound& measured : {equal, unequal}) {
        const double zeta = g * std::sqrt(measured.m_eff / k) / 2.0;
        ASSERT_LT(zeta, 0.8);
        EXPECT_NEAR(measured.restitution, linear_restitution(zeta), measured.omega_dt)
            << "m_eff " << measured.m_eff << ", k_n " << k << ", g " << g << ", zeta " << zeta;
      }
      // The heavier pair is the more damped at the same rate (at k_n = 1e4 by 0.05 to 0.2 in e,
      // far beyond the tolerance).
      EXPECT_LT(unequal.restitution, equal.restitution) << "k_n " << k << ", g " << g;
    }
  }
  // Overdamped (zeta = 2.6 for the equal pair at k_n = 1e4): no rebound.
  ContactParameters overdamped;
  overdamped.damping_per_mass = 1000.0;
  EXPECT_NEAR(rebound(overdamped, 1.0).restitution, 0.0, 1e-6);
}

TEST(ContactForce, ADampingPerMassIsThatRateTimesThePairsReducedMassAndTakesNoOtherDashpot) {
  // One evaluation of an overlapping, approaching 1 : 1.4 pair: the same force as the coefficient
  // gamma_n = g m_eff, and F_n = k_n delta + g m_eff (v_ij . n) by hand.
  const std::vector<ParticleSeed> seeds{
      ParticleSeed{0, 1.0, Vec3(4.0, 5, 5), Vec3(0.3, 0, 0), Vec3::Zero()},
      ParticleSeed{1, 1.4, Vec3(4.0 + 1.19, 5, 5), Vec3(-0.2, 0, 0), Vec3::Zero()}};
  const LeesEdwardsBox box(Vec3(10, 10, 10), 0.0);
  const double g = 70.0;
  const auto force_on_0 = [&](const ContactParameters& parameters) {
    ParticleSystem particles = make_particles(seeds, 1.0);
    NeighbourList list(0.0, 0.3);
    list.build(particles.position, particles.radius, box);
    ContactForce contact(parameters);
    contact.add_forces(ForceContext{box, list.pairs(), 1e-4}, particles);
    EXPECT_EQ(contact.contacts(particles).size(), 1u);
    return std::pair{particles.force[0], particles.mass[0] * particles.mass[1] / (particles.mass[0] + particles.mass[1])};
  };
  ContactParameters per_mass;
  per_mass.damping_per_mass = g;
  const auto [force, m_eff] = force_on_0(per_mass);
  ContactParameters coefficient;
  coefficient.damping = g * m_eff;
  const Vec3 same = force_on_0(coefficient).first;
  for (int c = 0; c < 3; ++c) EXPECT_DOUBLE_EQ(force[c], same[c]);
  EXPECT_NEAR(force.x(), -(stiffness * 0.01 + g * m_eff * 0.5), 1e-9);
  EXPECT_EQ(force.y(), 0.0);

  ContactParameters two = per_mass;
  two.damping = 1.0;
  EXPECT_THROW(ContactForce{two}, std::invalid_argument);
  two = per_mass;
  two.damping_ratio = 0.5;
  EXPECT_THROW(ContactForce{two}, std::invalid_argument);
  ContactParameters negative;
  negative.damping_per_mass = -1.0;
  EXPECT_THROW(ContactForce{negative}, std::invalid_argument);
}

TEST(ContactForce, NewtonsThirdLawHoldsExactlyAlsoForUnequalSpheresThroughTheImage) {
  // An overlapping pair of unequal spheres across the sheared y boundary, moving: the force
  // on j is the bitwise negation of the force on i.
  const std::vector<ParticleSeed> seeds{
      ParticleSeed{0, 1.0, Vec3(2.0, 0.1, 3.0), Vec3(0.3, -0.2, 0.1), Vec3::Zero()},
      ParticleSeed{1, 1.4, Vec3(2.0 + 0.35 + 1.7, 9.2, 3.1), Vec3(-0.1, 0.4, 0.0), Vec3::Zero()}};
  ParticleSystem particles = make_particles(seeds, 1.0);
  const LeesEdwardsBox box(Vec3(10, 10, 10), 1.0, 1.7);
  // The neighbour list finds the pair through the image below (image[1] = -1).
  NeighbourList list(0.0, 0.3);
  list.build(particles.position, particles.radius, box);
  ASSERT_EQ(list.pairs().size(), 1u);
  ContactForce contact({stiffness, 30.0});
  contact.add_forces(ForceContext{box, list.pairs(), 1e-4}, particles);
  ASSERT_EQ(contact.contacts(particles).size(), 1u);
  EXPECT_EQ(contact.contacts(particles)[0].separation.image[1], -1);
  EXPECT_GT(particles.force[0].norm(), 0.0);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(particles.force[0][c], -particles.force[1][c]);
  // Repulsive: the force on i points away from j.
  EXPECT_LT(particles.force[0].dot(contact.contacts(particles)[0].separation.branch), 0.0);
}

TEST(ContactForce, ManyBodyForcesSumToZero) {
  std::mt19937_64 engine(9);
  std::vector<ParticleSeed> seeds;
  for (std::uint64_t k = 0; k < 400; ++k) {
    seeds.push_back({k, k % 2 ? 1.0 : 1.4,
                     Vec3(testing::unit_random(engine) * 8, testing::unit_random(engine) * 8,
                          testing::unit_random(engine) * 8),
                     Vec3(testing::unit_random(engine) - 0.5, testing::unit_random(engine) - 0.5, 0.0), Vec3::Zero()});
  }
  ParticleSystem particles = make_particles(seeds, 1.0);
  const LeesEdwardsBox box(Vec3(8, 8, 8), 1.0, 2.9);
  NeighbourList list(0.0, 0.3);
  list.build(particles.position, particles.radius, box);
  ContactForce contact({stiffness, 10.0});
  contact.add_forces(ForceContext{box, list.pairs(), 1e-4}, particles);
  Vec3 sum = Vec3::Zero();
  double magnitude = 0.0;
  for (const Vec3& f : particles.force) {
    sum += f;
    magnitude += f.norm();
  }
  EXPECT_GT(contact.contacts(particles).size(), 100u);
  // Each pair contributes f and -f exactly; the total is the rounding of the summation.
  EXPECT_LT(sum.norm(), 1e-13 * magnitude);
}

// The prefetching pair loop (large systems) does the same arithmetic as the plain one: the
// same forces, torques and springs, bit for bit, over steps that stretch and break springs.
TEST(ContactForce, PrefetchingGivesBitwiseTheSameForcesTorquesAndSprings) {
  std::mt19937_64 engine(11);
  std::vector<ParticleSeed> seeds;
  for (std::uint64_t k = 0; k < 3000; ++k) {
    const auto r = [&] { return testing::unit_random(engine); };
    seeds.push_back({k, k % 2 ? 1.0 : 1.4, Vec3(16 * r(), 16 * r(), 16 * r()), Vec3(r() - 0.5, r() - 0.5, r() - 0.5),
                     Vec3(r() - 0.5, r() - 0.5, r() - 0.5)});
  }
  const LeesEdwardsBox box(Vec3(16, 16, 16), 1.0, 2.9);
  ContactParameters parameters{stiffness, 10.0};
  parameters.friction = 0.5;
  ContactForce plain(parameters, std::numeric_limits<std::size_t>::max());
  ContactForce prefetching(parameters, 0);
  ParticleSystem a = make_particles(seeds, 1.0);
  ParticleSystem b = a;
  NeighbourList list(0.0, 0.3);
  list.build(a.position, a.radius, box);
  for (int step = 0; step < 3; ++step) {
    ForceContext context{box, list.pairs(), 1e-2};
    context.pair_generation = list.builds();
    context.advance_history = step > 0;
    a.clear_forces();
    b.clear_forces();
    plain.add_forces(context, a);
    prefetching.add_forces(context, b);
    ASSERT_EQ(a.force, b.force) << "step " << step;
    ASSERT_EQ(a.torque, b.torque) << "step " << step;
    // Move the spheres apart a little (springs break, others form) for the next evaluation.
    for (std::size_t k = 0; k < a.size(); ++k) a.position[k] += 0.02 * a.velocity[k];
    b.position = a.position;
  }
  std::vector<TangentialSpring> springs_a;
  std::vector<TangentialSpring> springs_b;
  for (const Contact& c : plain.contacts(a)) springs_a.push_back({a.id[c.i], a.id[c.j], c.tangential_stretch});
  for (const Contact& c : prefetching.contacts(b)) springs_b.push_back({b.id[c.i], b.id[c.j], c.tangential_stretch});
  EXPECT_GT(springs_a.size(), 500u);
  ASSERT_EQ(springs_a.size(), springs_b.size());
  for (std::size_t k = 0; k < springs_a.size(); ++k) EXPECT_EQ(springs_a[k].stretch, springs_b[k].stretch) << k;
}

TEST(ContactForce, TheLanesGiveBitwiseTheScalarLoopsForcesTorquesSpringsAndStates) {
  // 3000 random moving, spinning spheres, evaluated over four steps (the first without the
  // slip, as a run's first evaluation; contacts forming and breaking in between) by the SIMD
  // lanes and by the scalar loop: every force, torque, spring, normal force and contact state
  // equal, for each friction law and dashpot the loop knows, and with a rider's force on the
  // touching pairs (the lubrication's, as multiple time steps put it in the contact loop).
  std::mt19937_64 engine(13);
  std::vector<ParticleSeed> seeds;
  for (std::uint64_t k = 0; k < 3000; ++k) {
    const auto r = [&] { return testing::unit_random(engine); };
    seeds.push_back({k, k % 2 ? 1.0 : 1.4, Vec3(16 * r(), 16 * r(), 16 * r()), Vec3(r() - 0.5, r() - 0.5, r() - 0.5),
                     Vec3(r() - 0.5, r() - 0.5, r() - 0.5)});
  }
  const LeesEdwardsBox box(Vec3(16, 16, 16), 1.0, 2.9);
  struct Case {
    const char* name;
    ContactParameters parameters;
  };
  std::vector<Case> cases;
  ContactParameters base{stiffness, 10.0};
  cases.push_back({"frictionless", base});
  ContactParameters sliding = base;
  sliding.friction = 0.05;  // most contacts on the cone
  cases.push_back({"mu 0.05", sliding});
  ContactParameters sticking = base;
  sticking.friction = 10.0;
  sticking.damping = 0.0;
  sticking.damping_ratio = 0.3;  // a per-pair dashpot from the masses
  cases.push_back({"mu 10, damping ratio", sticking});
  ContactParameters critical = base;
  critical.friction = 0.5;
  critical.critical_load = 0.5 * stiffness;  // F_n of an overlap 0.5: a part of the contacts below F_CLM
  cases.push_back({"CLM", critical});
  ContactParameters reduced = critical;
  reduced.cap = FrictionCap::reduced;
  cases.push_back({"CLM, reduced cap", reduced});
  for (const bool with_rider : {false, true}) {
    for (const Case& test : cases) {
      if (with_rider && test.parameters.critical_load > 0.0) continue;
      ContactForce scalar(test.parameters, ContactForce::default_prefetch_from_particles, ContactForce::Loop::scalar);
      ContactForce lanes(test.parameters);
      // A rider (multiple time steps: the touching pairs' normal lubrication in the contact loop).
      LubricationForce rider_a(LubricationParameters{LubricationModel::full, 1.0, 1e-2, 0.1}, 0.7);
      LubricationForce rider_b(LubricationParameters{LubricationModel::full, 1.0, 1e-2, 0.1}, 0.7);
      TouchingPairRider* const riders_a[] = {&rider_a};
      TouchingPairRider* const riders_b[] = {&rider_b};
      ParticleSystem a = make_particles(seeds, 1.0);
      ParticleSystem b = a;
      NeighbourList list(0.0, 0.3);
      list.build(a.position, a.radius, box);
      std::size_t states[3] = {0, 0, 0};
      for (int step = 0; step < 4; ++step) {
        ForceContext context{box, list.pairs(), 1e-2};
        context.pair_generation = list.builds();
        context.advance_history = step > 0;
        a.clear_forces();
        b.clear_forces();
        if (with_rider) context.riders = riders_a;
        scalar.add_forces(context, a);
        if (with_rider) context.riders = riders_b;
        lanes.add_forces(context, b);
        ASSERT_EQ(a.force, b.force) << test.name << ", step " << step << (with_rider ? ", with a rider" : "");
        ASSERT_EQ(a.torque, b.torque) << test.name << ", step " << step;
        const std::vector<Contact> expected = scalar.contacts(a);
        const std::vector<Contact> actual = lanes.contacts(b);
        ASSERT_EQ(expected.size(), actual.size()) << test.name;
        for (std::size_t k = 0; k < expected.size(); ++k) {
          ASSERT_EQ(expected[k].i, actual[k].i);
          ASSERT_EQ(expected[k].j, actual[k].j);
          EXPECT_EQ(expected[k].normal_force, actual[k].normal_force) << test.name << " " << k;
          EXPECT_EQ(expected[k].state, actual[k].state) << test.name << " " << k;
          EXPECT_EQ(expected[k].tangential_stretch, actual[k].tangential_stretch) << test.name << " " << k;
          ++states[static_cast<int>(expected[k].state)];
        }
        for (std::size_t k = 0; k < a.size(); ++k) a.position[k] += 0.02 * a.velocity[k];
        b.position = a.position;
      }
      if (test.parameters.friction > 0.0) {
        const auto count = [&](ContactState state) { return states[static_cast<int>(state)]; };
        EXPECT_GT(count(ContactState::sliding) + count(ContactState::sticking), 100u) << test.name;
        if (test.parameters.critical_load > 0.0) {
          EXPECT_GT(count(ContactState::frictionless), 100u) << test.name;
        }
      }
      if (with_rider) {
        const std::vector<LubricatedPair> expected = rider_a.pairs();
        const std::vector<LubricatedPair> actual = rider_b.pairs();
        ASSERT_GT(expected.size(), 1000u);
        ASSERT_EQ(expected.size(), actual.size());
        for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(expected[k].force_on_i, actual[k].force_on_i);
      }
    }
  }
}

}  // namespace
}  // namespace thicket::physics
