// The implicit squeeze (forces.lubrication.squeeze: implicit; docs/physics.md, "Implicit squeeze").
#include "thicket/physics/implicit_squeeze.hpp"

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "test_systems.hpp"
#include "thicket/framework/simulation_error.hpp"
#include "thicket/physics/dem_module.hpp"
#include "thicket/physics/lubrication_force.hpp"

namespace thicket::physics {
namespace {

constexpr double pi = std::numbers::pi;

TEST(ImplicitSqueeze, SolvesTheSystemOfManyPairsAsADenseCholeskyFactorisationDoes) {
  // 40 spheres of masses 0.1-10, 120 random pairs with resistances over eight decades (dt c/m
  // up to 1e5: far beyond the explicit limit 0.5) and image velocities: the conjugate gradients'
  // velocities against the dense system (M + dt R)(w - v) = dt (F + F_sq(v)) assembled here on
  // its own and solved by Cholesky (LLT). The solve stops at 1e-12 of the impulse; the
  // condition number here is at most ~1e6, so w is right to ~1e-6 of the change, 1e-9 of |w - v|
  // at most |w - v| ~ 1 here: tolerance 1e-7 absolute.
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const std::size_t n = 40;
  std::vector<double> mass(n);
  std::vector<Vec3> velocity(n);
  std::vector<Vec3> force(n);
  for (std::size_t k = 0; k < n; ++k) {
    mass[k] = std::pow(10.0, unit(random));
    velocity[k] = Vec3(unit(random), unit(random), unit(random));
    force[k] = 10.0 * Vec3(unit(random), unit(random), unit(random));
  }
  std::vector<SqueezedPair> pairs;
  std::uniform_int_distribution<std::uint32_t> index(0, n - 1);
  while (pairs.size() < 120) {
    const std::uint32_t i = index(random);
    const std::uint32_t j = index(random);
    if (i >= j) continue;
    const Vec3 normal = Vec3(unit(random), unit(random), unit(random)).normalized();
    pairs.push_back({i, j, normal, std::pow(10.0, 4.0 * unit(random)), 0.3 * unit(random)});
  }
  const double dt = 1e-2;
  std::vector<Vec3> solved;
  const SqueezeSolve solve = solve_squeeze(pairs, mass, velocity, force, dt, 1e-12, 1000, solved);
  EXPECT_TRUE(solve.converged);
  EXPECT_LE(solve.residual, 1e-12);
  EXPECT_GT(solve.iterations, 1);

  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 * n, 3 * n);
  Eigen::VectorXd rhs(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    a.block<3, 3>(3 * k, 3 * k) += mass[k] * Eigen::Matrix3d::Identity();
    rhs.segment<3>(3 * k) = dt * force[k];
  }
  for (const SqueezedPair& p : pairs) {
    const Eigen::Matrix3d block = dt * p.resistance * p.normal * p.normal.transpose();
    a.block<3, 3>(3 * p.i, 3 * p.i) += block;
    a.block<3, 3>(3 * p.j, 3 * p.j) += block;
    a.block<3, 3>(3 * p.i, 3 * p.j) -= block;
    a.block<3, 3>(3 * p.j, 3 * p.i) -= block;
    const double approach = p.normal.dot(velocity[p.i] - velocity[p.j]) + p.image_approach;
    rhs.segment<3>(3 * p.i) -= dt * p.resistance * approach * p.normal;
    rhs.segment<3>(3 * p.j) += dt * p.resistance * approach * p.normal;
  }
  const Eigen::VectorXd change = a.llt().solve(rhs);
  Vec3 momentum_change = Vec3::Zero();
  Vec3 impulse = Vec3::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(solved[k][c], velocity[k][c] + change[3 * k + c], 1e-7) << k;
    momentum_change += mass[k] * (solved[k] - velocity[k]);
    impulse += dt * force[k];
  }
  // The squeeze only exchanges momentum between the spheres of a pair.
  EXPECT_NEAR((momentum_change - impulse).norm(), 0.0, 1e-9 * impulse.norm());
}

TEST(ImplicitSqueeze, APairsApproachThroughTheImageIsBackwardEulerAtAnyStep) {
  // Two spheres (masses 1 and 3, m_eff = 3/4), no other force: (v_ij . n) at the solved
  // velocities is (v_ij . n)/(1 + dt c/m_eff) exactly, also with the image's velocity term s,
  // and the tangential velocities and the total momentum are unchanged.
  const std::vector<double> mass{1.0, 3.0};
  const std::vector<Vec3> velocity{Vec3(1.0, 0.5, 0.0), Vec3(-0.2, 0.1, 0.3)};
  const std::vector<Vec3> force(2, Vec3::Zero());
  const Vec3 normal = Vec3(1.0, 2.0, -0.5).normalized();
  const double m_eff = 0.75;
  for (const double step_over_tau : {0.1, 5.0, 1e4}) {
    const double c = 2.0e3;
    const double dt = step_over_tau * m_eff / c;
    const SqueezedPair pair{0, 1, normal, c, -0.4};
    std::vector<Vec3> solved;
    const SqueezeSolve solve =
        solve_squeeze(std::span<const SqueezedPair>(&pair, 1), mass, velocity, force, dt, 1e-14, 100, solved);
    EXPECT_TRUE(solve.converged);
    const double before = normal.dot(velocity[0] - velocity[1]) + pair.image_approach;
    const double after = normal.dot(solved[0] - solved[1]) + pair.image_approach;
    EXPECT_NEAR(after, before / (1.0 + step_over_tau), 1e-12 * std::abs(before)) << step_over_tau;
    const Vec3 tangential_before = (velocity[0] - velocity[1]) - normal.dot(velocity[0] - velocity[1]) * normal;
    const Vec3 tangential_after = (solved[0] - solved[1]) - normal.dot(solved[0] - solved[1]) * normal;
    EXPECT_NEAR((tangential_after - tangential_before).norm(), 0.0, 1e-12);
    EXPECT_NEAR((mass[0] * solved[0] + mass[1] * solved[1] - mass[0] * velocity[0] - mass[1] * velocity[1]).norm(),
                0.0, 1e-12);
  }
}

// --- In the module --------------------------------------------------------------------------

ParticleSeed sphere(std::uint64_t id, double diameter, const Vec3& x, const Vec3& v = Vec3::Zero()) {
  return ParticleSeed{id, diameter, x, v, Vec3::Zero()};
}

LubricationParameters implicit_squeeze(LubricationModel model = LubricationModel::normal) {
  LubricationParameters parameters;
  parameters.model = model;
  parameters.squeeze = SqueezeStep::implicit;
  parameters.squeeze_tolerance = 1e-13;
  return parameters;
}

std::unique_ptr<DemModule> two_spheres(const LubricationParameters& parameters, double gap, double w0, double dt) {
  const double a = 0.5;
  std::vector<std::unique_ptr<ForceTerm>> terms;
  terms.push_back(std::make_unique<LubricationForce>(parameters, a));
  DemOptions options;
  options.timestep = dt;
  // (The module takes any step: the limits are the scene's, docs/physics.md.)
  const std::vector<ParticleSeed> seeds{sphere(0, 2 * a, Vec3(4, 5, 5), Vec3(w0 / 2, 0, 0)),
                                        sphere(1, 2 * a, Vec3(4 + 2 * a + gap, 5, 5), Vec3(-w0 / 2, 0, 0))};
  return std::make_unique<DemModule>(make_particles(seeds, 1.0), LeesEdwardsBox(Vec3(10, 10, 10), 0.0), std::move(terms), options);
}

TEST(ImplicitSqueeze, ATouchingPairIsDampedWithoutOvershootAtFiveTimesTauV) {
  // Two equal spheres touching and closing at w0, lubrication alone: the pair stays at h_min
  // (c = 1.5 pi a^2/(gap_min a), constant), and the step is 5 tau_v (a = dt c/m_eff = 5). The
  // scheme's half-step velocities are backward Euler, w_{n+1/2} = w_{n-1/2}/(1 + a), and so are
  // its full-step ones from the second step on; the first kick uses the initial evaluation's
  // force, solved at w0, so w_1 = w0 ((1 + a/2)/(1 + a))^2 and w_n = w_1/(1 + a)^(n-1): a decay
  // without a change of sign. The explicit squeeze at the same step multiplies w by (1 - a) = -4
  // per step.
  const double a = 0.5;
  const double m_eff = 0.5 * (pi / 6.0);
  const double c = 1.5 * pi * a * a / (1e-3 * a);
  const double ratio = 5.0;
  const double dt = ratio * m_eff / c;
  const double w0 = 1e-3;
  auto implicit = two_spheres(implicit_squeeze(), 0.0, w0, dt);
  LubricationParameters explicit_parameters;
  auto explicit_ = two_spheres(explicit_parameters, 0.0, w0, dt);
  for (int n = 1; n <= 6; ++n) {
    implicit->advance(1);
    explicit_->advance(1);
    const auto& p = implicit->particles();
    const double w = (p.velocity[0] - p.velocity[1]).x();
    const double first = w0 * std::pow((1.0 + 0.5 * ratio) / (1.0 + ratio), 2);
    EXPECT_NEAR(w, first / std::pow(1.0 + ratio, n - 1), 1e-12 * w0) << n;
    EXPECT_GT(w, 0.0);
    const auto& q = explicit_->particles();
    EXPECT_GT(std::abs((q.velocity[0] - q.velocity[1]).x()), w0) << "the explicit squeeze should overshoot here";
  }
}

TEST(ImplicitSqueeze, AHeadOnApproachConvergesToTheLogarithmicLawAtFirstOrderInTheStep) {
  // The approach of LubricationForce.SqueezeFilmSlowsAHeadOnApproachLogarithmically, w(h) =
  // w0 + K ln(h/h0), K = (3/2) pi eta a^2/m_eff, taken with the implicit squeeze: the largest
  // error over the approach (up to t = 0.02, where h is about 4e-3) halves with the step, from
  // steps up to 1e-4 = 0.1 tau_v(h) at the end, tau_v(h) = m_eff h/(1.5 pi a^2), and stays
  // below the first-order estimate w0 dt/tau_v(h_end).
  const double a = 0.5;
  const double h0 = 0.02;
  const double w0 = 10.0;
  const double m_eff = 0.5 * (pi / 6.0);
  const double k = 1.5 * pi * a * a / m_eff;
  const auto largest_error = [&](double dt) {
    auto module = two_spheres(implicit_squeeze(), h0, w0, dt);
    double largest = 0.0;
    const auto steps = static_cast<std::int64_t>(std::round(0.02 / dt));
    for (std::int64_t s = 0; s < steps; ++s) {
      module->advance(1);
      const auto& p = module->particles();
      const double h = (p.position[1] - p.position[0]).norm() - 2 * a;
      const double w = (p.velocity[0] - p.velocity[1]).x();
      largest = std::max(largest, std::abs(w - (w0 + k * std::log(h / h0))));
    }
    return largest;
  };
  const double e1 = largest_error(1e-4);
  const double e2 = largest_error(5e-5);
  const double e3 = largest_error(2.5e-5);
  EXPECT_NEAR(e1 / e2, 2.0, 0.3);
  EXPECT_NEAR(e2 / e3, 2.0, 0.3);
  const double h_end = 4e-3;
  const double tau_end = m_eff * h_end / (1.5 * pi * a * a);
  EXPECT_LT(e3, w0 * 2.5e-5 / tau_end);
}

TEST(ImplicitSqueeze, TheRecordsAndTheForceAreTheSolvedSqueeze) {
  // A touching pair, lubrication alone: the force the step applied (the particles' force) is
  // the record's normal lubrication, -F_i . n, and the near-contact record of a pair inside
  // h_min carries it too; the `full` model's rest adds nothing along n.
  for (const LubricationModel model : {LubricationModel::normal, LubricationModel::full}) {
    const double a = 0.5;
    std::vector<std::unique_ptr<ForceTerm>> terms;
    terms.push_back(std::make_unique<LubricationForce>(implicit_squeeze(model), a));
    DemOptions options;
    options.timestep = 1e-4;
    const std::vector<ParticleSeed> seeds{sphere(0, 1.0, Vec3(3, 5, 5), Vec3(0.5, 0.1, 0)),
                                          sphere(1, 1.0, Vec3(4.0002, 5, 5), Vec3(-0.5, 0, 0))};
    DemModule module(make_particles(seeds, 1.0), LeesEdwardsBox(Vec3(10, 10, 10), 0.0), std::move(terms), options);
    module.advance(1);
    const auto near = module.snapshot(Need::near_contacts).near_contacts();
    ASSERT_EQ(near.size(), 1u);
    const Vec3 normal = (module.particles().position[1] - module.particles().position[0]).normalized();
    const double applied = -module.particles().force[0].dot(normal);
    EXPECT_GT(applied, 0.0);
    EXPECT_NEAR(near[0].normal_lubrication, applied, 1e-12 * applied);
  }
}

TEST(ImplicitSqueeze, ASolveThatDoesNotConvergeStopsTheRunSayingWhatToChange) {
  // A tolerance no solve reaches (1e-300 of the impulse, below round-off): the conjugate
  // gradients stop unconverged, and the module's checks stop the run naming the step, the
  // residual and the keys to change.
  // A zigzag chain of six touching spheres of two sizes, so that round-off leaves a residual.
  LubricationParameters parameters = implicit_squeeze();
  parameters.squeeze_tolerance = 1e-300;
  std::vector<ParticleSeed> seeds;
  double x = 2.0;
  for (std::uint64_t k = 0; k < 6; ++k) {
    const double d = k % 2 == 0 ? 1.0 : 1.4;
    if (k > 0) x += 0.5 * (d + (k % 2 == 0 ? 1.4 : 1.0)) * 0.98;
    seeds.push_back(sphere(k, d, Vec3(x, 5.0 + (k % 2 == 0 ? 0.0 : 0.2), 5.0), Vec3(0.3 * static_cast<double>(k), 0.1, -0.2)));
  }
  std::vector<std::unique_ptr<ForceTerm>> terms;
  terms.push_back(std::make_unique<LubricationForce>(parameters, 0.7));
  DemOptions options;
  options.timestep = 1e-4;
  try {
    // (The module's first evaluation, before any step, already solves.)
    DemModule module(make_particles(seeds, 1.0), LeesEdwardsBox(Vec3(12, 10, 10), 0.0), std::move(terms), options);
    module.advance(1);
    FAIL() << "no SimulationError";
  } catch (const SimulationError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("did not converge"), std::string::npos) << message;
    EXPECT_NE(message.find("forces.lubrication.squeeze_tolerance"), std::string::npos) << message;
    EXPECT_NE(message.find("step "), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace thicket::physics
