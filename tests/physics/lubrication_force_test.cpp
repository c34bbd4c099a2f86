#include "thicket/physics/lubrication_force.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>  // cross products
#include <gtest/gtest.h>

#include "test_systems.hpp"
#include "thicket/physics/contact_force.hpp"
#include "thicket/physics/stokes_drag.hpp"

namespace thicket::physics {
namespace {

constexpr double pi = std::numbers::pi;

// What one evaluation of the term gives for two spheres.
struct PairResult {
  Vec3 force_i = Vec3::Zero();
  Vec3 force_j = Vec3::Zero();
  Vec3 torque_i = Vec3::Zero();
  Vec3 torque_j = Vec3::Zero();
};

ParticleSeed sphere(std::uint64_t id, double diameter, const Vec3& x, const Vec3& v = Vec3::Zero(),
                    const Vec3& omega = Vec3::Zero()) {
  return ParticleSeed{id, diameter, x, v, omega};
}

PairResult evaluate(const LubricationForce& prototype, const std::vector<ParticleSeed>& seeds, const LeesEdwardsBox& box) {
  ParticleSystem particles = make_particles(seeds, 1.0);
  double largest = 0.0;
  for (const double a : particles.radius) largest = std::max(largest, a);
  LubricationForce term(prototype.parameters(), largest);
  // The pair with its periodic image, as the neighbour list finds it.
  std::vector<NeighbourPair> pairs{{0, 1}};
  const MinimumImage separation = box.minimum_image(particles.position[0], particles.position[1]);
  for (std::size_t c = 0; c < 3; ++c) pairs[0].image[c] = static_cast<std::int8_t>(separation.image[c]);
  term.add_forces(ForceContext{box, pairs, 1e-5}, particles);
  return {particles.force[0], particles.force[1], particles.torque[0], particles.torque[1]};
}

LubricationForce make_term(LubricationModel model, double viscosity = 1.0, double gap_min = 1e-3,
                           double gap_max = 0.05) {
  return LubricationForce(LubricationParameters{model, viscosity, gap_min, gap_max}, 1.0);
}

const LeesEdwardsBox quiescent_box(Vec3(10, 10, 10), 0.0);

// --- The spec's formulas, written out on their own (docs/physics.md, "Lubrication") ---------

struct SpecInput {
  double eta = 1.0;
  double a_i = 0.5;
  double a_j = 0.5;
  Vec3 n = Vec3::UnitX();
  double h_eff = 0.01;
  Vec3 v_ij = Vec3::Zero();
  Vec3 omega_i = Vec3::Zero();
  Vec3 omega_j = Vec3::Zero();
};

double spec_log(const SpecInput& s) { return std::log(0.5 * (s.a_i + s.a_j) / s.h_eff); }

Vec3 spec_full_force_on_i(const SpecInput& s) {
  const double beta = s.a_j / s.a_i;
  const double L = spec_log(s);
  const double squeeze = 6 * pi * s.eta * std::pow(s.a_i * s.a_j / (s.a_i + s.a_j), 2) / s.h_eff;
  const double X = 6 * pi * s.eta * s.a_i * beta * (1 + 7 * beta + beta * beta) / (5 * std::pow(1 + beta, 3)) * L;
  const double YA = 6 * pi * s.eta * s.a_i * 4 * beta * (2 + beta + 2 * beta * beta) / (15 * std::pow(1 + beta, 3)) * L;
  const double YB11 = -4 * pi * s.eta * s.a_i * s.a_i * beta * (4 + beta) / (5 * std::pow(1 + beta, 2)) * L;
  const double ib = 1 / beta;  // Y^B_21: Y^B_11 with a_i -> a_j, beta -> 1/beta
  const double YB21 = -4 * pi * s.eta * s.a_j * s.a_j * ib * (4 + ib) / (5 * std::pow(1 + ib, 2)) * L;
  const Mat3 tangent = Mat3::Identity() - s.n * s.n.transpose();
  return -(squeeze + X) * s.v_ij.dot(s.n) * s.n - YA * tangent * s.v_ij + YB11 * s.omega_i.cross(s.n) +
         YB21 * s.omega_j.cross(s.n);
}

Vec3 spec_full_torque_on_i(const SpecInput& s) {
  const double beta = s.a_j / s.a_i;
  const double L = spec_log(s);
  const double YB11 = -4 * pi * s.eta * s.a_i * s.a_i * beta * (4 + beta) / (5 * std::pow(1 + beta, 2)) * L;
  const double YC11 = 8 * pi * s.eta * std::pow(s.a_i, 3) * 2 * beta / (5 * (1 + beta)) * L;
  const double YC12 = 8 * pi * s.eta * std::pow(s.a_i, 3) * beta * beta / (10 * (1 + beta)) * L;
  const Mat3 tangent = Mat3::Identity() - s.n * s.n.transpose();
  return -YB11 * s.v_ij.cross(s.n) - tangent * (YC11 * s.omega_i + YC12 * s.omega_j);
}

// "Torque on j: swap i and j (n -> -n, beta -> 1/beta)".
SpecInput swapped(const SpecInput& s) {
  SpecInput t = s;
  t.a_i = s.a_j;
  t.a_j = s.a_i;
  t.n = -s.n;
  t.v_ij = -s.v_ij;
  t.omega_i = s.omega_j;
  t.omega_j = s.omega_i;
  return t;
}

void expect_near_vector(const Vec3& actual, const Vec3& expected, double relative, const char* what) {
  EXPECT_LE((actual - expected).norm(), relative * expected.norm()) << what << ": " << actual.transpose() << " vs "
                                                                    << expected.transpose();
}

// --- Squeeze --------------------------------------------------------------------------------

TEST(LubricationForce, HeadOnEqualSpheresFeelExactlyTheReynoldsSqueeze) {
  // F_i = -(3/2) pi eta a^2 / h (v_ij . n) n. Positions, gap and speeds are exact in binary, so
  // the code's product differs from this one only by the order of rounding: a few ulps
  // (tolerance 1e-14 relative).
  const double a = 0.5;
  const double h = 1.0 / 128.0;  // 0.016 abar, inside h_max = 0.05 abar
  const double eta = 1.75;
  const double u = 0.375;
  const PairResult r = evaluate(make_term(LubricationModel::normal, eta),
                                {sphere(0, 2 * a, Vec3(4, 5, 5), Vec3(u, 0, 0)),
                                 sphere(1, 2 * a, Vec3(4 + 2 * a + h, 5, 5), Vec3(-u, 0, 0))},
                                quiescent_box);
  const double expected = -1.5 * pi * eta * a * a / h * (2 * u);  // v_ij . n = 2u: closing
  EXPECT_NEAR(r.force_i.x(), expected, 1e-14 * std::abs(expected));
  EXPECT_EQ(r.force_i.y(), 0.0);
  EXPECT_EQ(r.force_i.z(), 0.0);
  EXPECT_LT(r.force_i.x(), 0.0);  // repulsive while closing: i is pushed away from j
  EXPECT_EQ(r.torque_i, Vec3::Zero());
}

TEST(LubricationForce, UnequalSpheresFeelTheReducedRadiusSqueezeAlongTheLineOfCentresOnly) {
  // 6 pi eta (a_i a_j/(a_i + a_j))^2 / h; the `normal` model ignores the tangential motion.
  const double a_i = 0.5;
  const double a_j = 0.7;
  const double h = 0.02;  // abar = 0.6: 0.033 abar
  const Vec3 n = Vec3(0.3, -0.5, 0.8).normalized();
  const Vec3 x_i(4, 5, 5);
  const Vec3 v_i(0.2, 0.1, -0.3);
  const Vec3 v_j(-0.1, 0.4, 0.2);
  const PairResult r = evaluate(make_term(LubricationModel::normal),
                                {sphere(0, 2 * a_i, x_i, v_i), sphere(1, 2 * a_j, x_i + (a_i + a_j + h) * n, v_j)},
                                quiescent_box);
  const double coefficient = 6 * pi * std::pow(a_i * a_j / (a_i + a_j), 2) / h;
  const Vec3 expected = -coefficient * (v_i - v_j).dot(n) * n;
  // The gap comes back through |r| - a_i - a_j from coordinates ~5 (ulp 9e-16): a relative
  // error of a few 1e-14 on h = 0.02, hence 1e-12.
  expect_near_vector(r.force_i, expected, 1e-12, "force on i");
  for (int c = 0; c < 3; ++c) EXPECT_EQ(r.force_j[c], -r.force_i[c]);
}

TEST(LubricationForce, BelowTheMinimumGapAndInOverlapTheForceUsesTheMinimumGap) {
  const double a = 0.5;  // abar = 0.5, h_min = 1e-3 abar = 5e-4
  const double h_min = 1e-3 * a;
  const double expected = -1.5 * pi * a * a / h_min * 1.0;  // v_ij . n = 1
  for (const double h : {1e-5, 0.0, -0.02}) {
    const PairResult r = evaluate(make_term(LubricationModel::normal),
                                  {sphere(0, 2 * a, Vec3(4, 5, 5), Vec3(0.5, 0, 0)),
                                   sphere(1, 2 * a, Vec3(4 + 2 * a + h, 5, 5), Vec3(-0.5, 0, 0))},
                                  quiescent_box);
    EXPECT_NEAR(r.force_i.x(), expected, 1e-14 * std::abs(expected)) << "h = " << h;
  }
}

TEST(LubricationForce, AtAndBeyondTheMaximumGapThereIsNoForceAndNoShiftInside) {
  // gap_max = 1/16, a = 0.5: h_max = 1/32 and |r| = 33/32 are exact in binary, so "at h_max" is
  // exactly at it.
  const double a = 0.5;
  const double h_max = 1.0 / 32.0;
  const LubricationForce term = make_term(LubricationModel::full, 1.0, 1e-3, 1.0 / 16.0);
  const auto at_gap = [&](double h) {
    return evaluate(term,
                    {sphere(0, 2 * a, Vec3(4, 5, 5), Vec3(0.5, 0.1, 0), Vec3(0, 0, 1)),
                     sphere(1, 2 * a, Vec3(4 + 2 * a + h, 5, 5), Vec3(-0.5, 0, 0))},
                    quiescent_box);
  };
  for (const double h : {h_max, h_max * (1 + 1e-12), 2 * h_max}) {
    const PairResult r = at_gap(h);
    EXPECT_EQ(r.force_i, Vec3::Zero()) << "h = " << h;
    EXPECT_EQ(r.torque_i, Vec3::Zero()) << "h = " << h;
    EXPECT_EQ(r.torque_j, Vec3::Zero()) << "h = " << h;
  }
  // Just inside, the normal force is the whole squeeze + log term at that gap: nothing is
  // subtracted to make it continuous (L = ln(abar/h) is not zero there).
  const double h = h_max * (1 - 1e-9);
  const PairResult inside = at_gap(h);
  const double L = std::log(a / h);
  const double normal = 1.5 * pi * a * a / h + 6 * pi * a * 9.0 / 40.0 * L;
  EXPECT_NEAR(inside.force_i.x(), -normal * 1.0, 1e-12 * normal);
}

// --- Newton's third law -------------------------------------------------------------------

TEST(LubricationForce, NewtonsThirdLawHoldsExactlyForUnequalSpheresInBothModelsThroughTheImage) {
  // Unequal spheres across the sheared y boundary, moving and spinning: F_j is the bitwise
  // negation of F_i (the pair force is computed once).
  const LeesEdwardsBox box(Vec3(10, 10, 10), 1.0, 1.7);
  std::mt19937_64 engine(5);
  const auto random_vector = [&] {
    return Vec3(testing::unit_random(engine) - 0.5, testing::unit_random(engine) - 0.5,
                testing::unit_random(engine) - 0.5);
  };
  for (const LubricationModel model : {LubricationModel::normal, LubricationModel::full}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Vec3 x_i(2.0, 0.1, 3.0);
      Vec3 n = random_vector();
      n.y() = -std::abs(n.y()) - 0.2;  // downwards, so that j lies beyond y = 0
      n.normalize();
      Vec3 x_j = x_i + (0.5 + 0.7 + 0.02 * testing::unit_random(engine)) * n;
      Vec3 ignored = Vec3::Zero();
      box.wrap(x_j, ignored);  // back in through the top, shifted by Delta
      ASSERT_GT(x_j.y(), 5.0);
      const PairResult r = evaluate(make_term(model), {sphere(0, 1.0, x_i, random_vector(), random_vector()),
                                                       sphere(1, 1.4, x_j, random_vector(), random_vector())},
                                    box);
      ASSERT_GT(r.force_i.norm(), 0.0);
      for (int c = 0; c < 3; ++c) EXPECT_EQ(r.force_j[c], -r.force_i[c]);
    }
  }
}

// --- The `full` model ---------------------------------------------------------------------

TEST(LubricationForce, FullModelMatchesTheSpecsFormulasForOneConfiguration) {
  SpecInput s;
  s.eta = 1.3;
  s.a_i = 0.5;
  s.a_j = 0.7;  // beta = 1.4
  s.n = Vec3(0.6, -0.3, 0.2).normalized();
  s.h_eff = 0.015;
  s.v_ij = Vec3(0.4, -0.2, 0.35);
  s.omega_i = Vec3(0.3, 1.1, -0.7);
  s.omega_j = Vec3(-0.5, 0.2, 0.9);
  const Vec3 x_i(4, 5, 5);
  const Vec3 v_j(0.1, 0.05, -0.2);
  const PairResult r =
      evaluate(make_term(LubricationModel::full, s.eta),
               {sphere(0, 2 * s.a_i, x_i, v_j + s.v_ij, s.omega_i),
                sphere(1, 2 * s.a_j, x_i + (s.a_i + s.a_j + s.h_eff) * s.n, v_j, s.omega_j)},
               quiescent_box);
  // Rounding of n and of the gap taken back from |r| (relative ~ 1e-16 * 1.2/0.015): 1e-12.
  expect_near_vector(r.force_i, spec_full_force_on_i(s), 1e-12, "force on i");
  expect_near_vector(r.torque_i, spec_full_torque_on_i(s), 1e-12, "torque on i");
  expect_near_vector(r.torque_j, spec_full_torque_on_i(swapped(s)), 1e-12, "torque on j");
  // The spec's force on j, by the same swap, is minus the force on i: F^L_j = -F^L_i holds in
  // the formulas themselves, not only because the code applies -F.
  expect_near_vector(spec_full_force_on_i(swapped(s)), -spec_full_force_on_i(s), 1e-14, "swapped spec force");
}

TEST(LubricationForce, TheSizesTableGivesBitwiseThePairsOwnResistances) {
  // The force loop takes each pair's gap-free coefficients from a table per pair of species;
  // a pair whose radii are not its species' (here: both spheres labelled species 0) is
  // computed directly. Both ways give the same bits, in both models, for both label orders,
  // apart (h = 0.015) and in overlap (at h_min: the table of resistances there).
  for (const LubricationModel model : {LubricationModel::normal, LubricationModel::full}) {
    for (const bool swap : {false, true}) {
      for (const double gap : {0.015, -0.01}) {
        const double a_i = swap ? 0.7 : 0.5;
        const double a_j = swap ? 0.5 : 0.7;
        const Vec3 n = Vec3(0.6, -0.3, 0.2).normalized();
        const std::vector<ParticleSeed> seeds{
            sphere(0, 2 * a_i, Vec3(4, 5, 5), Vec3(0.5, -0.15, 0.15), Vec3(0.3, 1.1, -0.7)),
            sphere(1, 2 * a_j, Vec3(4, 5, 5) + (a_i + a_j + gap) * n, Vec3(0.1, 0.05, -0.2), Vec3(-0.5, 0.2, 0.9))};
        const auto run = [&](bool relabel) {
          ParticleSystem particles = make_particles(seeds, 1.0);
          if (relabel) particles.species.assign(particles.size(), 0);
          LubricationForce term(LubricationParameters{model, 1.3, 1e-3, 0.05}, 0.7);
          const std::vector<NeighbourPair> pairs{{0, 1}};
          term.add_forces(ForceContext{quiescent_box, pairs, 1e-5}, particles);
          return std::array<Vec3, 3>{particles.force[0], particles.torque[0], particles.torque[1]};
        };
        const auto tabled = run(false);
        const auto direct = run(true);
        for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(tabled[k], direct[k]) << k << " at gap " << gap;
        EXPECT_GT(tabled[0].norm(), 0.0);
      }
    }
  }
}

// The full model's pair force and torques as the force loop wrote them in Eigen until
// 2026-12-18, each term one Eigen expression: the loop's scalar kernel (and any later rewrite of
// it) must give the same bits, so that a scene runs bitwise as before.
// `rest`: all of it but the normal resistance's part (multiple time steps' part apart, for a
// touching pair).
PairResult eigen_form_of_the_full_model(const LubricationParameters& parameters, const ParticleSystem& particles,
                                        const PairFrame& frame, const NeighbourPair& pair, bool rest = false) {
  const double a_i = particles.radius[pair.i];
  const double a_j = particles.radius[pair.j];
  const double touching = a_i + a_j;
  const Vec3 branch = frame.separation(particles.position[pair.i], particles.position[pair.j], pair.image);
  const double distance = std::sqrt(branch.x() * branch.x() + branch.y() * branch.y() + branch.z() * branch.z());
  const double inverse = 1.0 / distance;
  const Vec3 n(branch.x() * inverse, branch.y() * inverse, branch.z() * inverse);
  const double regularised_gap = parameters.gap_min * (0.5 * touching);
  const double effective_gap = !(distance - touching > regularised_gap) ? regularised_gap : distance - touching;
  const LubricationResistance resistance =
      lubrication_resistance(LubricationModel::full, parameters.viscosity, a_i, a_j, effective_gap);
  const Vec3 v_ij = frame.relative_velocity(particles.velocity[pair.i], particles.velocity[pair.j], pair.image);
  const double approach = v_ij.x() * n.x() + v_ij.y() * n.y() + v_ij.z() * n.z();
  const Vec3& omega_i = particles.angular_velocity[pair.i];
  const Vec3& omega_j = particles.angular_velocity[pair.j];
  Vec3 force_on_i = rest ? Vec3(Vec3::Zero()) : Vec3(-resistance.normal() * approach * n);
  const Vec3 tangential_velocity = v_ij - approach * n;
  force_on_i += -resistance.shear * tangential_velocity + resistance.pump_i * omega_i.cross(n) +
                resistance.pump_j * omega_j.cross(n);
  const Vec3 slide = v_ij.cross(n);
  const auto tangential = [&n](const Vec3& w) { return Vec3(w - w.dot(n) * n); };
  PairResult result;
  result.force_i = force_on_i;
  result.force_j = -force_on_i;
  result.torque_i =
      -resistance.pump_i * slide - tangential(resistance.rotation_i * omega_i + resistance.rotation_ij * omega_j);
  result.torque_j =
      -resistance.pump_j * slide - tangential(resistance.rotation_j * omega_j + resistance.rotation_ij * omega_i);
  return result;
}

// The `normal` model's pair force as the scalar loop writes it: -(S (v_ij . n)) n.
PairResult scalar_form_of_the_normal_model(const LubricationParameters& parameters, const ParticleSystem& particles,
                                           const PairFrame& frame, const NeighbourPair& pair) {
  const double a_i = particles.radius[pair.i];
  const double a_j = particles.radius[pair.j];
  const double touching = a_i + a_j;
  const Vec3 branch = frame.separation(particles.position[pair.i], particles.position[pair.j], pair.image);
  const double distance = std::sqrt(branch.x() * branch.x() + branch.y() * branch.y() + branch.z() * branch.z());
  const double inverse = 1.0 / distance;
  const Vec3 n(branch.x() * inverse, branch.y() * inverse, branch.z() * inverse);
  const double regularised_gap = parameters.gap_min * (0.5 * touching);
  const double effective_gap = !(distance - touching > regularised_gap) ? regularised_gap : distance - touching;
  const double squeeze =
      lubrication_resistance(LubricationModel::normal, parameters.viscosity, a_i, a_j, effective_gap).squeeze;
  const Vec3 v_ij = frame.relative_velocity(particles.velocity[pair.i], particles.velocity[pair.j], pair.image);
  const double normal = squeeze * (v_ij.x() * n.x() + v_ij.y() * n.y() + v_ij.z() * n.z());
  PairResult result;
  result.force_i = Vec3(-normal * n.x(), -normal * n.y(), -normal * n.z());
  result.force_j = -result.force_i;
  return result;
}

TEST(LubricationForce, TheFullModelsKernelGivesBitwiseItsEigenForm) {
  // Random unequal pairs through the sheared boundary, apart (inside and beyond h_min, where
  // the logarithm is computed) and in overlap, moving and spinning: every component equal.
  const LeesEdwardsBox box(Vec3(10, 10, 10), 1.0, 1.7);
  const LubricationParameters parameters{LubricationModel::full, 1.3, 1e-2, 0.1};
  std::mt19937_64 engine(11);
  const auto random_vector = [&] {
    return Vec3(testing::unit_random(engine) - 0.5, testing::unit_random(engine) - 0.5,
                testing::unit_random(engine) - 0.5);
  };
  int beyond_gap_min = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const double d_i = trial % 2 == 0 ? 1.0 : 1.4;
    const double d_j = trial % 3 == 0 ? 1.0 : 1.4;
    const Vec3 x_i(2.0, 0.1, 3.0);
    Vec3 n = random_vector();
    n.y() = -std::abs(n.y()) - 0.2;  // downwards, so that j lies beyond y = 0
    n.normalize();
    // Gaps from -0.01 (overlap) to 0.05 of the mean radius (h_min is 0.01 of it).
    const double mean_radius = 0.25 * (d_i + d_j);
    const double gap = (-0.01 + 0.06 * testing::unit_random(engine)) * mean_radius;
    if (gap > parameters.gap_min * mean_radius) ++beyond_gap_min;
    Vec3 x_j = x_i + (0.5 * (d_i + d_j) + gap) * n;
    Vec3 ignored = Vec3::Zero();
    box.wrap(x_j, ignored);
    const std::vector<ParticleSeed> seeds{sphere(0, d_i, x_i, random_vector(), random_vector()),
                                          sphere(1, d_j, x_j, random_vector(), random_vector())};
    ParticleSystem particles = make_particles(seeds, 1.0);
    LubricationForce term(parameters, 0.7);
    std::vector<NeighbourPair> pairs{{0, 1}};
    const MinimumImage separation = box.minimum_image(particles.position[0], particles.position[1]);
    for (std::size_t c = 0; c < 3; ++c) pairs[0].image[c] = static_cast<std::int8_t>(separation.image[c]);
    const ForceContext context{box, pairs, 1e-5};
    term.add_forces(context, particles);
    const PairResult expected = eigen_form_of_the_full_model(parameters, particles, context.pair_frame(), pairs[0]);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(particles.force[0][c], expected.force_i[c]) << trial;
      EXPECT_EQ(particles.force[1][c], expected.force_j[c]) << trial;
      EXPECT_EQ(particles.torque[0][c], expected.torque_i[c]) << trial;
      EXPECT_EQ(particles.torque[1][c], expected.torque_j[c]) << trial;
    }
    ASSERT_GT(expected.force_i.norm(), 0.0);
  }
  EXPECT_GT(beyond_gap_min, 100);  // most trials compute the logarithm, not the h_min table
}

TEST(LubricationForce, ManyPairsInLanesSumToBitwiseTheEigenFormAddedInPairOrder) {
  // 140 random unequal spheres in a sheared box, every pair within reach (and some beyond it)
  // listed: the loop's batches of 64 pairs in SIMD lanes, the last one part-filled, add up to
  // each sphere's force and torque exactly what the Eigen form (the `full` model) or the scalar
  // form (`normal`) gives added pair by pair, for the whole model and for multiple time steps'
  // part apart (the touching pairs without their normal resistance).
  const LeesEdwardsBox box(Vec3(5, 5, 5), 1.0, 1.7);
  for (const LubricationModel model : {LubricationModel::full, LubricationModel::normal}) {
    for (const PairPart part : {PairPart::all, PairPart::apart}) {
      const LubricationParameters parameters{model, 1.3, 1e-2, 0.1};
      std::mt19937_64 engine(12);
      const auto random_vector = [&] {
        return Vec3(testing::unit_random(engine) - 0.5, testing::unit_random(engine) - 0.5,
                    testing::unit_random(engine) - 0.5);
      };
      std::vector<ParticleSeed> seeds;
      for (std::uint64_t k = 0; k < 140; ++k) {
        const Vec3 x(5 * testing::unit_random(engine), 5 * testing::unit_random(engine), 5 * testing::unit_random(engine));
        seeds.push_back(sphere(k, k % 2 == 0 ? 1.0 : 1.4, x, random_vector(), random_vector()));
      }
      ParticleSystem particles = make_particles(seeds, 1.0);
      std::vector<NeighbourPair> pairs;
      for (std::uint32_t i = 0; i < particles.size(); ++i) {
        for (std::uint32_t j = i + 1; j < particles.size(); ++j) {
          const MinimumImage separation = box.minimum_image(particles.position[i], particles.position[j]);
          const double touching = particles.radius[i] + particles.radius[j];
          if (separation.branch.norm() > touching * 1.1) continue;
          NeighbourPair pair{i, j};
          for (std::size_t c = 0; c < 3; ++c) pair.image[c] = static_cast<std::int8_t>(separation.image[c]);
          pairs.push_back(pair);
        }
      }
      ASSERT_GT(pairs.size(), 200u);
      ForceContext context{box, pairs, 1e-5};
      context.part = part;
      std::vector<Vec3> force(particles.size(), Vec3::Zero());
      std::vector<Vec3> torque(particles.size(), Vec3::Zero());
      std::size_t within_reach = 0;
      for (const NeighbourPair& pair : pairs) {
        const double touching = particles.radius[pair.i] + particles.radius[pair.j];
        const double reach = touching + parameters.gap_max * (0.5 * touching);
        const Vec3 r = context.pair_frame().separation(particles.position[pair.i], particles.position[pair.j], pair.image);
        if (r.x() * r.x() + r.y() * r.y() + r.z() * r.z() >= reach * reach) continue;
        // The part apart leaves the touching pairs' normal resistance to the substeps.
        const bool is_touching = r.x() * r.x() + r.y() * r.y() + r.z() * r.z() < touching * touching;
        const bool rest = part == PairPart::apart && is_touching;
        if (rest && model == LubricationModel::normal) continue;
        ++within_reach;
        const PairResult result =
            model == LubricationModel::full
                ? eigen_form_of_the_full_model(parameters, particles, context.pair_frame(), pair, rest)
                : scalar_form_of_the_normal_model(parameters, particles, context.pair_frame(), pair);
        torque[pair.i] += result.torque_i;
        torque[pair.j] += result.torque_j;
        force[pair.i] += result.force_i;
        force[pair.j] -= result.force_i;
      }
      ASSERT_GT(within_reach, 64u);  // more than one batch
      ASSERT_LT(within_reach, pairs.size());
      LubricationForce term(parameters, 0.7);
      term.add_forces(context, particles);
      for (std::size_t k = 0; k < particles.size(); ++k) {
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(particles.force[k][c], force[k][c]) << k;
          EXPECT_EQ(particles.torque[k][c], torque[k][c]) << k;
        }
      }
      EXPECT_EQ(term.pairs().size(), within_reach);
    }
  }
}

TEST(LubricationForce, FullModelTermsOneByOneForEqualSpheres) {
  // Equal spheres (beta = 1), each motion alone, against the coefficients simplified by hand:
  // X = (27/20) pi eta a L, Y^A = pi eta a L, Y^B_11 = Y^B_21 = -pi eta a^2 L,
  // Y^C_11 = (8/5) pi eta a^3 L, Y^C_12 = (2/5) pi eta a^3 L, with L = ln(a/h).
  const double a = 0.5;
  const double h = 1.0 / 128.0;  // exact in binary, like the positions: only the arithmetic rounds
  const double L = std::log(a / h);
  const Vec3 x_i(4, 5, 5);
  const Vec3 x_j = x_i + Vec3(2 * a + h, 0, 0);  // n = x_hat
  const LubricationForce term = make_term(LubricationModel::full);
  const double tolerance = 1e-14;

  // Shear: i slides along y past j at rest.
  PairResult r = evaluate(term, {sphere(0, 1.0, x_i, Vec3(0, 1, 0)), sphere(1, 1.0, x_j)}, quiescent_box);
  expect_near_vector(r.force_i, Vec3(0, -pi * a * L, 0), tolerance, "shear force");
  // Torque -Y^B_11 (v_ij x n) = -pi eta a^2 L z_hat on both spheres.
  expect_near_vector(r.torque_i, Vec3(0, 0, -pi * a * a * L), tolerance, "shear torque on i");
  expect_near_vector(r.torque_j, Vec3(0, 0, -pi * a * a * L), tolerance, "shear torque on j");

  // Pump: i spins about z; Y^B_11 (omega_i x n) = -pi a^2 L (z x x) = -pi a^2 L y_hat.
  r = evaluate(term, {sphere(0, 1.0, x_i, Vec3::Zero(), Vec3(0, 0, 1)), sphere(1, 1.0, x_j)}, quiescent_box);
  expect_near_vector(r.force_i, Vec3(0, -pi * a * a * L, 0), tolerance, "pump force");
  // Rotation: -(I - nn).(Y^C_11 omega_i) on i, -(I - nn).(Y^C_12 omega_i) on j.
  expect_near_vector(r.torque_i, Vec3(0, 0, -1.6 * pi * a * a * a * L), tolerance, "rotation torque on i");
  expect_near_vector(r.torque_j, Vec3(0, 0, -0.4 * pi * a * a * a * L), tolerance, "rotation torque on j");

  // Spin about the line of centres couples to nothing at this order.
  r = evaluate(term, {sphere(0, 1.0, x_i, Vec3::Zero(), Vec3(2, 0, 0)), sphere(1, 1.0, x_j)}, quiescent_box);
  EXPECT_EQ(r.force_i, Vec3::Zero());
  EXPECT_LE(r.torque_i.norm(), 1e-15);
  EXPECT_LE(r.torque_j.norm(), 1e-15);

  // Squeeze: the 1/h term plus X.
  r = evaluate(term, {sphere(0, 1.0, x_i, Vec3(1, 0, 0)), sphere(1, 1.0, x_j)}, quiescent_box);
  expect_near_vector(r.force_i, Vec3(-(1.5 * pi * a * a / h + 27.0 / 20.0 * pi * a * L), 0, 0), tolerance,
                     "squeeze force");
}

TEST(LubricationForce, SwappingTheLabelsOfAnUnequalPairGivesEachSphereTheSameForceAndTorque) {
  // beta -> 1/beta: the same physical pair with the large sphere as i. Forces and torques on
  // each sphere agree to rounding (the pair is evaluated with n and v_ij reversed).
  const Vec3 x_small(4, 5, 5);
  const Vec3 x_large = x_small + (0.5 + 0.7 + 0.012) * Vec3(0.2, 0.9, -0.4).normalized();
  const Vec3 v_small(0.3, -0.1, 0.2), v_large(-0.2, 0.25, 0.05);
  const Vec3 w_small(0.7, -0.4, 1.2), w_large(-0.3, 0.8, 0.1);
  for (const LubricationModel model : {LubricationModel::normal, LubricationModel::full}) {
    const LubricationForce term = make_term(model);
    const PairResult small_first =
        evaluate(term, {sphere(0, 1.0, x_small, v_small, w_small), sphere(1, 1.4, x_large, v_large, w_large)},
                 quiescent_box);
    const PairResult large_first =
        evaluate(term, {sphere(0, 1.4, x_large, v_large, w_large), sphere(1, 1.0, x_small, v_small, w_small)},
                 quiescent_box);
    expect_near_vector(large_first.force_j, small_first.force_i, 1e-12, "force on the small sphere");
    expect_near_vector(large_first.force_i, small_first.force_j, 1e-12, "force on the large sphere");
    if (model == LubricationModel::full) {
      expect_near_vector(large_first.torque_j, small_first.torque_i, 1e-12, "torque on the small sphere");
      expect_near_vector(large_first.torque_i, small_first.torque_j, 1e-12, "torque on the large sphere");
    }
  }
}

// --- Relative motion and the Lees-Edwards image -----------------------------------------

TEST(LubricationForce, AnAffinePairAcrossTheShearedBoundaryFeelsWhatTheSamePairFeelsInsideTheBox) {
  // In the affine flow v_ij = -gdot r_y x_hat, also across the boundary, where j's image moves
  // with gdot L_y relative to the box. So an affine pair straddling y = 0 feels exactly what the
  // same pair (same branch vector, same spins) feels in the middle of the box, and for
  // `normal` that is the squeeze of v_ij . n = -gdot r_y n_x.
  const double gdot = 0.8;
  const LeesEdwardsBox box(Vec3(10, 10, 10), gdot, 3.3);
  const SimpleShearFlow flow = box.flow();
  const Vec3 branch = (0.5 + 0.7 + 0.01) * Vec3(0.7, -0.6, 0.3).normalized();
  const Vec3 x_i(2.0, 0.2, 5.0);
  Vec3 x_j = x_i + branch;  // y < 0: put it back into the box through the bottom
  Vec3 ignored = Vec3::Zero();
  box.wrap(x_j, ignored);
  ASSERT_GT(x_j.y(), 9.0);
  const Vec3 omega = flow.angular_velocity();
  for (const LubricationModel model : {LubricationModel::normal, LubricationModel::full}) {
    const LubricationForce term = make_term(model);
    const PairResult across = evaluate(term, {sphere(0, 1.0, x_i, flow.velocity_at(x_i), omega),
                                              sphere(1, 1.4, x_j, flow.velocity_at(x_j), omega)},
                                       box);
    const Vec3 y_i(2.0, 5.0, 5.0);
    const PairResult inside = evaluate(term, {sphere(0, 1.0, y_i, flow.velocity_at(y_i), omega),
                                              sphere(1, 1.4, y_i + branch, flow.velocity_at(y_i + branch), omega)},
                                       box);
    ASSERT_GT(inside.force_i.norm(), 0.0);
    expect_near_vector(across.force_i, inside.force_i, 1e-11, "force");
    if (model == LubricationModel::full) {
      expect_near_vector(across.torque_i, inside.torque_i, 1e-11, "torque on i");
      expect_near_vector(across.torque_j, inside.torque_j, 1e-11, "torque on j");
    } else {
      const Vec3 n = branch.normalized();
      const double h = branch.norm() - 1.2;
      const double squeeze = 6 * pi * std::pow(0.35 / 1.2, 2) / h;
      expect_near_vector(across.force_i, -squeeze * (-gdot * branch.y() * n.x()) * n, 1e-11, "squeeze");
    }
  }
}

TEST(LubricationForce, APairMovingRigidlyAcrossTheShearedBoundaryFeelsNothing) {
  // j's own velocity is i's minus the image velocity, so j's image moves with i: v_ij = 0.
  // Without the Lees-Edwards velocity this pair would see v_ij = gdot L_y x_hat.
  const double gdot = 1.0;
  const LeesEdwardsBox box(Vec3(10, 10, 10), gdot, 6.1);
  const Vec3 x_i(2.0, 9.9, 5.0);
  Vec3 x_j = x_i + (1.2 + 0.01) * Vec3(0.5, 0.8, 0.0).normalized();
  const Vec3 v_i(0.5, 0.25, 0.0);  // exact in binary, so v_i - gdot L_y + gdot L_y is v_i exactly
  Vec3 v_j = v_i;
  box.wrap(x_j, v_j);  // through the top: v_j,x -= gdot L_y
  ASSERT_LT(x_j.y(), 1.0);
  for (const LubricationModel model : {LubricationModel::normal, LubricationModel::full}) {
    const PairResult r = evaluate(make_term(model), {sphere(0, 1.0, x_i, v_i), sphere(1, 1.4, x_j, v_j)}, box);
    EXPECT_EQ(r.force_i, Vec3::Zero());
    EXPECT_EQ(r.torque_i, Vec3::Zero());
    EXPECT_EQ(r.torque_j, Vec3::Zero());
  }
}

TEST(LubricationForce, APairAlongTheVorticityMovingAndSpinningWithTheFlowFeelsNothing) {
  // r along z: the affine velocities are equal (r_y = 0), and omega_inf is along n, so no
  // term of either model acts. (A pair with r_y != 0 does feel the flow: v_ij = -gdot r_y x_hat.)
  const LeesEdwardsBox box(Vec3(10, 10, 10), 1.0, 0.0);
  const SimpleShearFlow flow = box.flow();
  const Vec3 x_i(3, 4, 5);
  const Vec3 x_j = x_i + Vec3(0, 0, 1.2 + 0.01);
  for (const LubricationModel model : {LubricationModel::normal, LubricationModel::full}) {
    const PairResult r = evaluate(make_term(model), {sphere(0, 1.0, x_i, flow.velocity_at(x_i), flow.angular_velocity()),
                                                     sphere(1, 1.4, x_j, flow.velocity_at(x_j), flow.angular_velocity())},
                                  box);
    EXPECT_EQ(r.force_i, Vec3::Zero());
    EXPECT_EQ(r.torque_i, Vec3::Zero());
    EXPECT_EQ(r.torque_j, Vec3::Zero());
  }
}

// --- Stress -------------------------------------------------------------------------------

TEST(LubricationForce, AnAffinePairOnTheCompressionalAxisGivesPositiveShearStressAndPressure) {
  // n = (1, -1, 0)/sqrt 2 (compressional axis of u = gdot y x_hat), r = |r| n: affine
  // v_ij . n = -gdot r_y n_x = gdot |r|/2 > 0 (closing), so F_i = -c gdot |r|/2 n, with c the
  // squeeze coefficient. sigma^L = (1/V) sym(r (x) F_i) = -(c gdot |r|^2 / 2V) nn, and
  // n_x n_y = -1/2: sigma_xy = c gdot |r|^2/(4V) > 0, p = -tr/3 = c gdot |r|^2/(6V) > 0.
  const double gdot = 1.0;
  const LeesEdwardsBox box(Vec3(10, 10, 10), gdot);
  const SimpleShearFlow flow = box.flow();
  const double h = 0.01;
  const double distance = 1.0 + h;
  const Vec3 n = Vec3(1, -1, 0).normalized();
  const Vec3 x_i(4, 5, 5);
  const Vec3 x_j = x_i + distance * n;
  ParticleSystem particles = make_particles(std::vector<ParticleSeed>{sphere(0, 1.0, x_i, flow.velocity_at(x_i)),
                                                                      sphere(1, 1.0, x_j, flow.velocity_at(x_j))},
                                            1.0);
  LubricationForce term(LubricationParameters{}, 0.5);
  const std::vector<NeighbourPair> pairs{{0, 1}};
  const ForceContext context{box, pairs, 1e-5};
  term.add_forces(context, particles);
  StressParts stress;
  term.add_stress(context, particles, stress);
  const double c = 1.5 * pi * 0.25 / h;
  const double scale = c * gdot * distance * distance / box.volume();
  // h from |r| - 1 loses ~1e-16/h relative: 1e-12.
  EXPECT_NEAR(stress.lubrication(0, 1), scale / 4, 1e-12 * scale);
  EXPECT_NEAR(stress.lubrication(1, 0), scale / 4, 1e-12 * scale);
  EXPECT_NEAR(-stress.lubrication.trace() / 3, scale / 6, 1e-12 * scale);
  EXPECT_EQ(stress.contact, Mat3::Zero());
}

TEST(LubricationForce, AffinePairsAlwaysAddPositiveShearStress) {
  // For any affine pair, v_ij . n = -gdot |r| n_x n_y, so in the `normal` model
  // sigma_xy = c gdot |r|^2 n_x^2 n_y^2 / V >= 0: the lubrication dissipates.
  const double gdot = 1.0;
  const LeesEdwardsBox box(Vec3(10, 10, 10), gdot);
  const SimpleShearFlow flow = box.flow();
  std::mt19937_64 engine(17);
  for (int trial = 0; trial < 50; ++trial) {
    const Vec3 n = Vec3(testing::unit_random(engine) - 0.5, testing::unit_random(engine) - 0.5,
                        testing::unit_random(engine) - 0.5)
                       .normalized();
    const double h = 0.002 + 0.02 * testing::unit_random(engine);
    const Vec3 x_i(4, 5, 5);
    const Vec3 x_j = x_i + (1.2 + h) * n;
    ParticleSystem particles = make_particles(
        std::vector<ParticleSeed>{sphere(0, 1.0, x_i, flow.velocity_at(x_i)), sphere(1, 1.4, x_j, flow.velocity_at(x_j))},
        1.0);
    LubricationForce term(LubricationParameters{}, 0.7);
    const std::vector<NeighbourPair> pairs{{0, 1}};
    const ForceContext context{box, pairs, 1e-5};
    term.add_forces(context, particles);
    StressParts stress;
    term.add_stress(context, particles, stress);
    const double c = 6 * pi * std::pow(0.35 / 1.2, 2) / h;
    const double expected = c * gdot * std::pow((1.2 + h) * n.x() * n.y(), 2) / box.volume();
    EXPECT_NEAR(stress.lubrication(0, 1), expected, 1e-11 * c * std::pow(1.2 + h, 2) / box.volume());
    EXPECT_GE(stress.lubrication(0, 1), 0.0);
  }
}

// --- In the module --------------------------------------------------------------------------

std::unique_ptr<DemModule> module_of(std::vector<ParticleSeed> seeds, std::vector<std::unique_ptr<ForceTerm>> terms,
                                     double gdot, double dt, const Vec3& box = Vec3(10, 10, 10)) {
  DemOptions options;
  options.timestep = dt;
  return std::make_unique<DemModule>(make_particles(seeds, 1.0), LeesEdwardsBox(box, gdot), std::move(terms), options);
}

TEST(LubricationForce, SqueezeFilmSlowsAHeadOnApproachLogarithmically) {
  // Two equal spheres, lubrication only: with w = v_ij . n = -dh/dt and m_eff = m/2,
  // m_eff dw/dt = -(3/2) pi eta a^2 w / h, so dw/dh = K/h, K = (3/2) pi eta a^2 / m_eff, and
  // w(h) = w0 + K ln(h/h0) while h > h_min. The scheme evaluates the force with velocities half
  // a step old, a first-order error of relative size dt/tau_v(h) (tau_v = m_eff h/(1.5 pi a^2)
  // >= 4.8e-4 here, dt = 1e-6), which accumulates to a few 1e-4 of w0 over the approach:
  // tolerance 1e-3 w0 on w, hence at most 1e-3 w0/K ~ 2e-3 relative on the final gap (tolerance 1%).
  const double a = 0.5;
  const double h0 = 0.02;
  const double w0 = 10.0;
  std::vector<std::unique_ptr<ForceTerm>> terms;
  terms.push_back(std::make_unique<LubricationForce>(LubricationParameters{}, a));
  auto module = module_of({sphere(0, 2 * a, Vec3(4, 5, 5), Vec3(w0 / 2, 0, 0)),
                           sphere(1, 2 * a, Vec3(4 + 2 * a + h0, 5, 5), Vec3(-w0 / 2, 0, 0))},
                          std::move(terms), 0.0, 1e-6);
  const double m_eff = 0.5 * module->particles().mass[0];
  const double K = 1.5 * pi * a * a / m_eff;
  int samples = 0;
  for (int s = 0; s < 20000; ++s) {
    module->advance(1);
    const auto& p = module->particles();
    const double h = (p.position[1] - p.position[0]).norm() - 2 * a;
    const double w = (p.velocity[0] - p.velocity[1]).x();
    if (s % 1000 == 999) {
      EXPECT_NEAR(w, w0 + K * std::log(h / h0), 1e-3 * w0) << "h = " << h;
      ++samples;
    }
  }
  EXPECT_GE(samples, 10);
  // The spheres stop short of contact, at h0 exp(-w0/K) (above h_min = 5e-4 here).
  const auto& p = module->particles();
  EXPECT_NEAR((p.position[1] - p.position[0]).norm() - 2 * a, h0 * std::exp(-w0 / K), 0.01 * h0 * std::exp(-w0 / K));
}

TEST(LubricationForce, ContactRecordsCarryTheLubricationNormalForceWhateverTheTermOrder) {
  // An overlapping pair closing at 1: the lubrication part along -n is the squeeze at h_min,
  // 1.5 pi a^2/(1e-3 a) (v_ij . n), positive (repulsive). A near pair out of contact gets no record.
  const double a = 0.5;
  const double expected = 1.5 * pi * a * a / (1e-3 * a) * 1.0;
  for (const bool lubrication_first : {false, true}) {
    std::vector<std::unique_ptr<ForceTerm>> terms;
    auto lubrication = std::make_unique<LubricationForce>(LubricationParameters{}, a);
    auto contact = std::make_unique<ContactForce>(ContactParameters{1e4, 0.0});
    if (lubrication_first) {
      terms.push_back(std::move(lubrication));
      terms.push_back(std::move(contact));
    } else {
      terms.push_back(std::move(contact));
      terms.push_back(std::move(lubrication));
    }
    auto module = module_of({sphere(0, 1.0, Vec3(3, 5, 5), Vec3(0.5, 0, 0)), sphere(1, 1.0, Vec3(3.995, 5, 5), Vec3(-0.5, 0, 0)),
                             sphere(2, 1.0, Vec3(6, 5, 5)), sphere(3, 1.0, Vec3(7.01, 5, 5))},
                            std::move(terms), 0.0, 1e-7);
    const auto contacts = module->snapshot(Need::contacts).contacts();
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].i, 0u);
    EXPECT_EQ(contacts[0].j, 1u);
    EXPECT_NEAR(contacts[0].normal_lubrication, expected, 1e-12 * expected);
    EXPECT_NEAR(contacts[0].normal_contact, 1e4 * 0.005, 1e-9);
    EXPECT_NEAR(contacts[0].normal_total(), contacts[0].normal_contact + expected, 1e-9);
  }
}

TEST(LubricationForce, NearContactsAreThePairsInsideTheRegularisedGapWithTheirSqueezeForce) {
  // gap_min 1e-2, abar = 0.5: h_min = 5e-3. Pair (0, 1) overlaps (a contact, not a near one);
  // (2, 3) at h = 2e-3 < h_min closing at 1 (a near contact: squeeze at h_min, 1.5 pi a^2/h_min);
  // (4, 5) at h = 8e-3 > h_min (neither).
  const double a = 0.5;
  const double h_min = 1e-2 * a;
  std::vector<std::unique_ptr<ForceTerm>> terms;
  terms.push_back(std::make_unique<ContactForce>(ContactParameters{1e4, 0.0}));
  terms.push_back(std::make_unique<LubricationForce>(LubricationParameters{LubricationModel::normal, 1.0, 1e-2, 0.05}, a));
  auto module = module_of({sphere(0, 1.0, Vec3(2, 2, 5)), sphere(1, 1.0, Vec3(2.995, 2, 5)),
                           sphere(2, 1.0, Vec3(2, 5, 5), Vec3(0.5, 0, 0)), sphere(3, 1.0, Vec3(3.002, 5, 5), Vec3(-0.5, 0, 0)),
                           sphere(4, 1.0, Vec3(2, 8, 5)), sphere(5, 1.0, Vec3(3.008, 8, 5))},
                          std::move(terms), 0.0, 1e-7);
  const SnapshotView& view = module->snapshot(Need::contacts | Need::near_contacts);
  ASSERT_EQ(view.contacts().size(), 1u);
  ASSERT_EQ(view.near_contacts().size(), 1u);
  const ContactRecord& near = view.near_contacts()[0];
  EXPECT_EQ(near.i, 2u);
  EXPECT_EQ(near.j, 3u);
  EXPECT_NEAR(near.overlap, -2e-3, 1e-12);
  const double expected = 1.5 * pi * a * a / h_min * 1.0;
  EXPECT_NEAR(near.normal_lubrication, expected, 1e-9 * expected);
  EXPECT_EQ(near.normal_contact, 0.0);
  EXPECT_EQ(near.state, ContactState::frictionless);
  EXPECT_LT((near.branch - Vec3(1.002, 0, 0)).norm(), 1e-12);
  // Not asked for: not built, and asking says so.
  EXPECT_THROW((void)module->snapshot(Need::contacts).near_contacts(), UnrequestedSnapshotData);
}

TEST(LubricationForce, LubricationAloneModelsAFluidAndAddsItsStressOnceWithDrag) {
  // A hydrodynamic term brings the isolated-particle stresslet 5 phi eta E_inf
  // (sigma_xy = 2.5 phi eta gdot) and the solvent (eta gdot); drag and lubrication together
  // add them once; a dry scene (contact only) has none.
  const double gdot = 0.5;
  const std::vector<ParticleSeed> seeds{sphere(0, 1.0, Vec3(2, 2, 2)), sphere(1, 1.4, Vec3(6, 6, 6))};
  const double phi = pi / 6 * (1 + std::pow(1.4, 3)) / 1000.0;
  const auto stress_of = [&](bool drag, bool lubrication, bool contact) {
    std::vector<std::unique_ptr<ForceTerm>> terms;
    if (contact) terms.push_back(std::make_unique<ContactForce>(ContactParameters{}));
    if (drag) terms.push_back(std::make_unique<StokesDrag>(1.0));
    if (lubrication) terms.push_back(std::make_unique<LubricationForce>(LubricationParameters{}, 0.7));
    auto module = module_of(seeds, std::move(terms), gdot, 1e-4);
    return module->snapshot(Need::stress).stress();
  };
  for (const auto& [drag, lubrication] : {std::pair{false, true}, std::pair{true, true}, std::pair{true, false}}) {
    const StressParts stress = stress_of(drag, lubrication, false);
    EXPECT_NEAR(stress.stresslet(0, 1), 2.5 * phi * gdot, 1e-15) << drag << lubrication;
    EXPECT_NEAR(stress.solvent(0, 1), gdot, 1e-15) << drag << lubrication;
  }
  const StressParts dry = stress_of(false, false, true);
  EXPECT_EQ(dry.stresslet, Mat3::Zero());
  EXPECT_EQ(dry.solvent, Mat3::Zero());
}

TEST(LubricationForce, TheNeighbourListReachesTheLargestPairsMaximumGap) {
  std::vector<std::unique_ptr<ForceTerm>> terms;
  terms.push_back(std::make_unique<LubricationForce>(LubricationParameters{LubricationModel::normal, 1.0, 1e-3, 0.1}, 0.7));
  const auto module = module_of({sphere(0, 1.0, Vec3(2, 2, 2)), sphere(1, 1.4, Vec3(6, 6, 6))}, std::move(terms), 0.0, 1e-4);
  ASSERT_NE(module->neighbour_list(), nullptr);
  EXPECT_DOUBLE_EQ(module->neighbour_list()->reach(), 0.1 * 0.7);
}

TEST(LubricationForce, RefusesAnInconsistentGapWindow) {
  EXPECT_THROW(LubricationForce(LubricationParameters{LubricationModel::normal, 1.0, 0.05, 0.05}, 0.5),
               std::invalid_argument);
  EXPECT_THROW(LubricationForce(LubricationParameters{LubricationModel::normal, 0.0, 1e-3, 0.05}, 0.5),
               std::invalid_argument);
}

}  // namespace
}  // namespace thicket::physics
