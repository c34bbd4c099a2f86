// The tangential spring with history, the Coulomb cap, the critical load model and the contact
// torques of ContactForce, against the formulas of the spec's "Contacts" derived independently.
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "test_systems.hpp"
#include "thicket/physics/contact_force.hpp"
#include "thicket/physics/stokes_drag.hpp"

namespace thicket::physics {
namespace {

constexpr double stiffness = 1e4;
constexpr double ratio = 2.0 / 7.0;
constexpr double tangential_stiffness = ratio * stiffness;
constexpr double dt = 1e-3;

ContactParameters frictional(double mu, double critical_load = 0.0, FrictionCap cap = FrictionCap::full) {
  ContactParameters parameters;
  parameters.stiffness = stiffness;
  parameters.tangential_ratio = ratio;
  parameters.friction = mu;
  parameters.critical_load = critical_load;
  parameters.cap = cap;
  return parameters;
}

// Two spheres (ids 0, 1) touching along the unit vector `n` from i to j with overlap `overlap`,
// evaluated directly through ContactForce (no integration: positions and velocities are set
// by the test).
struct TwoSpheres {
  TwoSpheres(double radius_i, double radius_j, const Vec3& n, double overlap)
      : particles(make_particles(std::vector<ParticleSeed>{{0, 2.0 * radius_i, centre, Vec3::Zero(), Vec3::Zero()},
                                                           {1, 2.0 * radius_j, centre, Vec3::Zero(), Vec3::Zero()}},
                                 1.0)) {
    place(n.normalized(), overlap);
  }
  void place(const Vec3& n, double overlap) {
    particles.position[0] = centre;
    particles.position[1] = centre + (particles.radius[0] + particles.radius[1] - overlap) * n;
  }
  Vec3 n() const { return (particles.position[1] - particles.position[0]).normalized(); }
  double overlap() const {
    return particles.radius[0] + particles.radius[1] - (particles.position[1] - particles.position[0]).norm();
  }
  // The slip of i's surface over j's at the contact point, from the velocities of the two
  // material points there (x_i + a_i n on i, x_j - a_j n on j), tangential part.
  Vec3 slip() const {
    const Vec3 normal = n();
    const Vec3 on_i = particles.velocity[0] + particles.angular_velocity[0].cross(particles.radius[0] * normal);
    const Vec3 on_j = particles.velocity[1] + particles.angular_velocity[1].cross(-particles.radius[1] * normal);
    const Vec3 relative = on_i - on_j;
    return relative - relative.dot(normal) * normal;
  }
  Contact evaluate(ContactForce& term) {
    particles.clear_forces();
    term.add_forces(ForceContext{box, pairs, dt}, particles);
    EXPECT_EQ(term.contacts(particles).size(), 1u);
    return term.contacts(particles).front();
  }

  Vec3 centre{6.0, 6.0, 6.0};
  ParticleSystem particles;
  LeesEdwardsBox box{Vec3::Constant(12.0), 0.0};
  std::vector<NeighbourPair> pairs{{0, 1}};
};

const Vec3 oblique = Vec3(1.0, 2.0, -0.5).normalized();

void set_motion(TwoSpheres& pair) {
  // Translation with a normal component (it must not enter the slip) and spins of both.
  pair.particles.velocity[0] = Vec3(0.3, -0.7, 1.1);
  pair.particles.velocity[1] = Vec3(-0.2, 0.1, 0.4);
  pair.particles.angular_velocity[0] = Vec3(0.5, 0.2, -0.3);
  pair.particles.angular_velocity[1] = Vec3(-0.1, 0.6, 0.2);
}

TEST(Friction, StickingSpringIsKtTimesTheIntegratedSlip) {
  // Fixed geometry and a constant slip below the cap: s = K dt v_t after K evaluations, so
  // F_t = -k_t K dt v_t. Rounding: K additions and K projections, a few ulps each.
  TwoSpheres pair(0.5, 0.7, oblique, 0.01);
  set_motion(pair);
  const Vec3 slip = pair.slip();
  ContactForce term(frictional(10.0));
  const int evaluations = 20;
  for (int k = 0; k < evaluations; ++k) (void)pair.evaluate(term);
  const Contact contact = term.contacts(pair.particles).front();
  EXPECT_EQ(contact.state, ContactState::sticking);
  const Vec3 expected = -tangential_stiffness * evaluations * dt * slip;
  EXPECT_LT((contact.tangential_force - expected).norm(), 1e-12 * expected.norm());
  EXPECT_NEAR(contact.tangential_force.norm(), tangential_stiffness * std::abs(evaluations * dt) * slip.norm(),
              1e-12 * expected.norm());
  EXPECT_LT((contact.tangential_stretch + contact.tangential_force / tangential_stiffness).norm(),
            1e-15 * contact.tangential_stretch.norm());
  // The force on i is the normal spring plus the tangential force.
  const Vec3 total = -stiffness * pair.overlap() * pair.n() + expected;
  EXPECT_LT((pair.particles.force[0] - total).norm(), 1e-11 * total.norm());
}

TEST(Friction, StickingSpringIntegratesTheSlipThroughTheIntegrator) {
  // Two spheres held in place by enormous masses and inertias, spinning about z: the slip is
  // (a_i + a_j) omega z x n, constant, and after K steps |F_t| = k_t K dt (a_i + a_j) omega.
  // The initial evaluation advances nothing, so exactly K increments. The contact's forces
  // change omega by T dt/I ~ 1e-18 per step: negligible against the 1e-12 tolerance.
  const double omega = 0.1;
  std::vector<ParticleSeed> seeds{{0, 1.0, Vec3(3, 3, 3), Vec3::Zero(), Vec3(0, 0, omega)},
                                  {1, 1.0, Vec3(3.99, 3, 3), Vec3::Zero(), Vec3(0, 0, omega)}};
  DemOptions options;
  options.timestep = dt;
  DemModule module(make_particles(seeds, 1e20), LeesEdwardsBox(Vec3::Constant(6.0), 0.0),
                   testing::contact_only(frictional(1.0)), options);
  const int steps = 100;
  module.advance(steps);
  const SnapshotView& view = module.snapshot(Need::contacts);
  ASSERT_EQ(view.contacts().size(), 1u);
  const ContactRecord& record = view.contacts()[0];
  EXPECT_EQ(record.state, ContactState::sticking);
  // z x x = y: i's surface moves along +y relative to j's, so the force on i is along -y.
  const Vec3 expected = -tangential_stiffness * steps * dt * (0.5 + 0.5) * omega * Vec3::UnitY();
  EXPECT_LT((record.tangential - expected).norm(), 1e-12 * expected.norm());
  EXPECT_NEAR(record.normal_contact, stiffness * 0.01, 1e-9);
  EXPECT_LT(record.tangential.norm(), record.normal_contact);  // below the cap mu |F_n|, mu = 1
}

TEST(Friction, SlidingContactSitsOnTheCoulombCap) {
  // A slip that outgrows mu |F_n| within a few steps: afterwards |F_t| = mu |F_n| to round-off,
  // F_t opposes the slip, and the spring holds exactly s = -F_t/k_t.
  TwoSpheres pair(0.5, 0.7, oblique, 0.01);
  set_motion(pair);
  const Vec3 slip = pair.slip();
  const double mu = 0.2;
  ContactForce term(frictional(mu));
  for (int k = 0; k < 50; ++k) (void)pair.evaluate(term);
  const Contact contact = term.contacts(pair.particles).front();
  ASSERT_EQ(contact.state, ContactState::sliding);
  EXPECT_NEAR(contact.normal_force, stiffness * 0.01, 1e-10);
  EXPECT_NEAR(contact.tangential_force.norm(), mu * contact.normal_force, 1e-14 * mu * contact.normal_force);
  EXPECT_LT((contact.tangential_force.normalized() + slip.normalized()).norm(), 1e-12);
  EXPECT_LT((contact.tangential_stretch + contact.tangential_force / tangential_stiffness).norm(),
            1e-15 * contact.tangential_stretch.norm());
  EXPECT_EQ(term.tangential_springs(pair.particles).size(), 1u);
  EXPECT_EQ(term.tangential_springs(pair.particles)[0].stretch, contact.tangential_stretch);
}

TEST(Friction, RigidlyRotatedStickingContactKeepsItsForce) {
  // Build a spring, then turn the pair about z through its midpoint without slip: velocities
  // Omega x (x - c) and spins Omega |r|/(a_i + a_j), so the two contact points move together
  // (v_t = 0 to rounding). Step (1) carries the stretch into each new tangent plane at
  // constant length, so |F_t| stays what it was, to round-off over 100 steps. A stretch in the
  // plane of rotation turns with the pair exactly: F_t = R(theta) F_t(0).
  const auto rotate = [](const Vec3& stretch_slip) {
    TwoSpheres pair(0.5, 0.5, Vec3::UnitX(), 0.01);
    ContactForce term(frictional(10.0));
    pair.particles.velocity[0] = stretch_slip;
    for (int k = 0; k < 10; ++k) (void)pair.evaluate(term);
    const Vec3 initial_force = term.contacts(pair.particles).front().tangential_force;
    const Vec3 centre = 0.5 * (pair.particles.position[0] + pair.particles.position[1]);
    const Vec3 arm_i = pair.particles.position[0] - centre;
    const Vec3 arm_j = pair.particles.position[1] - centre;
    const double rate = 10.0;  // Omega: 0.01 rad per step
    const Vec3 omega = rate * Vec3::UnitZ();
    const double distance = (arm_j - arm_i).norm();
    const int steps = 100;
    for (int k = 1; k <= steps; ++k) {
      const Eigen::AngleAxisd turn(rate * dt * k, Vec3::UnitZ());
      pair.particles.position[0] = centre + turn * arm_i;
      pair.particles.position[1] = centre + turn * arm_j;
      pair.particles.velocity[0] = omega.cross(turn * arm_i);
      pair.particles.velocity[1] = omega.cross(turn * arm_j);
      pair.particles.angular_velocity[0] = omega * distance / 1.0;
      pair.particles.angular_velocity[1] = omega * distance / 1.0;
      EXPECT_LT(pair.slip().norm(), 1e-14);  // rounding of velocities ~ rate * 0.5 = 5
      (void)pair.evaluate(term);
    }
    const Contact contact = term.contacts(pair.particles).front();
    EXPECT_EQ(contact.state, ContactState::sticking);
    EXPECT_NEAR(contact.tangential_force.norm(), initial_force.norm(), 1e-12 * initial_force.norm());
    return std::pair{initial_force, contact.tangential_force};
  };
  (void)rotate(Vec3(0.0, 0.3, 0.4));  // stretch partly along the rotation axis
  const auto [before, after] = rotate(Vec3(0.0, 0.5, 0.0));
  const Eigen::AngleAxisd total(10.0 * dt * 100, Vec3::UnitZ());
  EXPECT_LT((after - total * before).norm(), 1e-12 * before.norm());
}

TEST(Friction, CriticalLoadSwitchesFrictionOnExactlyAboveTheThreshold) {
  // F_CLM = 100 = k_n delta at delta = 0.01. Just below: F_t = 0, no torque, frictionless,
  // no spring kept. Just above: a fresh spring, s = v_t dt. Falling below again forgets it.
  const double critical = 100.0;
  TwoSpheres pair(0.5, 0.5, Vec3::UnitX(), 0.01 * (1.0 - 1e-6));
  pair.particles.velocity[0] = Vec3(0, 0, 0.1);
  const Vec3 fresh = -tangential_stiffness * dt * pair.slip();
  ContactForce term(frictional(0.5, critical));

  const auto below = [&] {
    pair.place(Vec3::UnitX(), 0.01 * (1.0 - 1e-6));
    const Contact& contact = pair.evaluate(term);
    EXPECT_LT(contact.normal_force, critical);
    EXPECT_EQ(contact.state, ContactState::frictionless);
    EXPECT_EQ(contact.tangential_force, Vec3::Zero());
    EXPECT_EQ(contact.tangential_stretch, Vec3::Zero());
    EXPECT_EQ(pair.particles.torque[0], Vec3::Zero());
    EXPECT_TRUE(term.tangential_springs(pair.particles).empty());
  };
  const auto above = [&] {
    pair.place(Vec3::UnitX(), 0.01 * (1.0 + 1e-6));
    return pair.evaluate(term);
  };
  below();
  below();
  const Contact& switched_on = above();
  EXPECT_GT(switched_on.normal_force, critical);
  EXPECT_EQ(switched_on.state, ContactState::sticking);
  EXPECT_LT((switched_on.tangential_force - fresh).norm(), 1e-14 * fresh.norm());
  for (int k = 0; k < 5; ++k) (void)above();
  EXPECT_NEAR(term.contacts(pair.particles).front().tangential_force.norm(), 6.0 * fresh.norm(), 1e-12 * fresh.norm());
  below();
  const Contact& again = above();
  EXPECT_LT((again.tangential_force - fresh).norm(), 1e-14 * fresh.norm());
}

TEST(Friction, CapIsMuTimesTheLoadOrTheLoadAboveTheCriticalOne) {
  // Sliding at |F_n| = 300 with F_CLM = 100 and mu = 0.5: the full cap is 150, the reduced
  // (LF_DEM) cap 0.5 (300 - 100) = 100.
  const auto sliding_force = [](FrictionCap cap) {
    TwoSpheres pair(0.5, 0.5, oblique, 0.03);
    set_motion(pair);
    ContactForce term(frictional(0.5, 100.0, cap));
    for (int k = 0; k < 100; ++k) (void)pair.evaluate(term);
    const Contact contact = term.contacts(pair.particles).front();
    EXPECT_EQ(contact.state, ContactState::sliding);
    EXPECT_NEAR(contact.normal_force, 300.0, 1e-9);
    return std::pair{contact.tangential_force.norm(), contact.normal_force};
  };
  const auto [full, load_full] = sliding_force(FrictionCap::full);
  EXPECT_NEAR(full, 0.5 * load_full, 1e-14 * full);
  const auto [reduced, load_reduced] = sliding_force(FrictionCap::reduced);
  EXPECT_NEAR(reduced, 0.5 * (load_reduced - 100.0), 1e-13 * reduced);
}

TEST(Friction, TheTermHandsOutTheLawItBoundsTheSlidingForceWith) {
  // What observers get (ModelView::friction) is the law of the force loop: a sliding contact
  // sits on law.bound(|F_n|), for both caps, and is active by law.active(|F_n|).
  for (const FrictionCap cap : {FrictionCap::full, FrictionCap::reduced}) {
    TwoSpheres pair(0.5, 0.5, oblique, 0.03);
    set_motion(pair);
    ContactForce term(frictional(0.5, 100.0, cap));
    const std::optional<FrictionLaw> law = term.friction_law();
    ASSERT_TRUE(law);
    EXPECT_EQ(law->friction, 0.5);
    EXPECT_EQ(law->critical_load, 100.0);
    EXPECT_EQ(law->cap, cap);
    for (int k = 0; k < 100; ++k) (void)pair.evaluate(term);
    const Contact contact = term.contacts(pair.particles).front();
    ASSERT_EQ(contact.state, ContactState::sliding);
    const double load = std::abs(contact.normal_force);
    EXPECT_TRUE(law->active(load));
    EXPECT_NEAR(contact.tangential_force.norm(), law->bound(load), 1e-13 * law->bound(load));
  }
  // A frictionless contact term still has its law (mu = 0); other terms have none.
  EXPECT_FALSE(ContactForce(ContactParameters{}).friction_law()->frictional());
  EXPECT_FALSE(StokesDrag(1.0).friction_law());
}

TEST(Friction, TorquesHaveTheSpecsSignAndMagnitudeAndOpposeTheSlip) {
  for (const double radius_j : {0.5, 0.7}) {
    TwoSpheres pair(0.5, radius_j, oblique, 0.02);
    set_motion(pair);
    const Vec3 slip = pair.slip();
    ContactForce term(frictional(1.0));
    for (int k = 0; k < 3; ++k) (void)pair.evaluate(term);
    const Contact contact = term.contacts(pair.particles).front();
    ASSERT_EQ(contact.state, ContactState::sticking);
    const Vec3 f_t = contact.tangential_force;
    const Vec3 n = pair.n();
    const double a_i = pair.particles.radius[0];
    const double a_j = pair.particles.radius[1];
    const Vec3& t_i = pair.particles.torque[0];
    const Vec3& t_j = pair.particles.torque[1];
    // T_i = a_i n x F_t and T_j = a_j n x F_t (same sign), of size a |F_t| as F_t is tangential.
    EXPECT_LT((t_i - a_i * n.cross(f_t)).norm(), 1e-13 * t_i.norm());
    EXPECT_LT((t_j - a_j * n.cross(f_t)).norm(), 1e-13 * t_j.norm());
    EXPECT_NEAR(t_i.norm(), a_i * f_t.norm(), 1e-12 * t_i.norm());
    EXPECT_NEAR(t_j.norm(), a_j * f_t.norm(), 1e-12 * t_j.norm());
    // Both spheres roll against the slip: the rate of change of the slip that the contact's
    // forces and torques cause, (I - nn)[F_i/m_i - F_j/m_j + (a_i T_i/I_i + a_j T_j/I_j) x n],
    // is (1/m_i + 1/m_j + a_i^2/I_i + a_j^2/I_j) F_t, and F_t opposes v_t.
    const ParticleSystem& p = pair.particles;
    const Vec3 rate = p.force[0] / p.mass[0] - p.force[1] / p.mass[1] +
                      (a_i * t_i / p.inertia[0] + a_j * t_j / p.inertia[1]).cross(n);
    const Vec3 tangential_rate = rate - rate.dot(n) * n;
    const double mobility = 1.0 / p.mass[0] + 1.0 / p.mass[1] + a_i * a_i / p.inertia[0] + a_j * a_j / p.inertia[1];
    EXPECT_LT((tangential_rate - mobility * f_t).norm(), 1e-10 * mobility * f_t.norm());
    EXPECT_LT(f_t.dot(slip), 0.0);
    // Angular momentum: the pair's forces (F on i, -F on j) have the moment (x_i - x_j) x F =
    // -r x F about any point; with the torques the total is (a_i + a_j - |r|) n x F_t =
    // delta n x F_t, which vanishes only as the overlap does (the contact point is taken at
    // distance a_i, a_j from the centres, as the spec says, not at the overlap's midplane).
    const Vec3 r = p.position[1] - p.position[0];
    const Vec3 total = t_i + t_j - r.cross(p.force[0]);
    const Vec3 expected = pair.overlap() * n.cross(f_t);
    EXPECT_LT((total - expected).norm(), 1e-12 * p.force[0].norm());
    EXPECT_GT(expected.norm(), 1e-3 * t_i.norm());  // the balance is not trivially zero
  }
}

TEST(Friction, NewtonsThirdLawHoldsExactlyForTheTangentialForceThroughTheImage) {
  // Unequal spheres across the sheared y boundary, moving and spinning: the total contact
  // force on j is the bitwise negation of that on i.
  const std::vector<ParticleSeed> seeds{
      ParticleSeed{0, 1.0, Vec3(2.0, 0.1, 3.0), Vec3(0.3, -0.2, 0.1), Vec3(0.4, -1.0, 2.0)},
      ParticleSeed{1, 1.4, Vec3(2.0 + 0.35 + 1.7, 9.2, 3.1), Vec3(-0.1, 0.4, 0.0), Vec3(0.2, 0.3, -0.5)}};
  ParticleSystem particles = make_particles(seeds, 1.0);
  const LeesEdwardsBox box(Vec3(10, 10, 10), 1.0, 1.7);
  // The neighbour list finds the pair through the image below (image[1] = -1).
  NeighbourList list(0.0, 0.3);
  list.build(particles.position, particles.radius, box);
  ASSERT_EQ(list.pairs().size(), 1u);
  ContactForce term(frictional(0.5));
  for (int k = 0; k < 3; ++k) {
    particles.clear_forces();
    term.add_forces(ForceContext{box, list.pairs(), dt}, particles);
  }
  ASSERT_EQ(term.contacts(particles).size(), 1u);
  EXPECT_EQ(term.contacts(particles)[0].separation.image[1], -1);
  EXPECT_GT(term.contacts(particles)[0].tangential_force.norm(), 0.0);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(particles.force[0][c], -particles.force[1][c]);
}

TEST(Friction, ContactStressIncludesTheTangentialForce) {
  // sigma^C = (1/V) sym(r (x) F_i) with F_i the whole contact force on i.
  TwoSpheres pair(0.5, 0.7, oblique, 0.01);
  set_motion(pair);
  ContactForce term(frictional(1.0));
  for (int k = 0; k < 5; ++k) (void)pair.evaluate(term);
  StressParts stress;
  term.add_stress(ForceContext{pair.box, pair.pairs, dt}, pair.particles, stress);
  const Vec3 r = pair.particles.position[1] - pair.particles.position[0];
  const Mat3 outer = r * pair.particles.force[0].transpose();
  const Mat3 expected = 0.5 * (outer + outer.transpose()) / pair.box.volume();
  EXPECT_LT((stress.contact - expected).norm(), 1e-12 * expected.norm());
  const Mat3 tangential = r * term.contacts(pair.particles).front().tangential_force.transpose() / pair.box.volume();
  EXPECT_GT(tangential.norm(), 1e-2 * expected.norm());  // the tangential part matters here
}

TEST(Friction, FrictionlessContactsKeepNoHistoryAndExertNoTorque) {
  TwoSpheres pair(0.5, 0.7, oblique, 0.01);
  set_motion(pair);
  ContactForce term(frictional(0.0));
  (void)term.restore_tangential_springs(std::vector<TangentialSpring>{{0, 1, Vec3(0.1, 0.0, 0.0)}});
  for (int k = 0; k < 5; ++k) {
    const Contact& contact = pair.evaluate(term);
    EXPECT_EQ(contact.state, ContactState::frictionless);
    EXPECT_EQ(contact.tangential_force, Vec3::Zero());
    EXPECT_EQ(pair.particles.torque[0], Vec3::Zero());
    EXPECT_EQ(pair.particles.torque[1], Vec3::Zero());
    EXPECT_TRUE(term.tangential_springs(pair.particles).empty());
  }
  // The force is the normal spring alone.
  const Vec3 normal = -stiffness * pair.overlap() * pair.n();
  EXPECT_LT((pair.particles.force[0] - normal).norm(), 1e-11 * normal.norm());
}

}  // namespace
}  // namespace thicket::physics
