// Eq. 3's closed-form tail integral against quadrature, and Eq. 4's limits.
#include "thicket/analysis/force_distribution_model.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace thicket::analysis {
namespace {

// Composite Simpson on [t, t + 80 / beta] (the tail beyond is below e^-80 of the integrand's scale),
// with 200 000 intervals: the error ~ h^4 f'''' is < 1e-12 here.
double simpson_tail(const ForceDistributionParameters& p, double t) {
  const double end = t + 80.0 / p.beta;
  const int intervals = 200000;
  const double h = (end - t) / intervals;
  double sum = force_density(p, t) + force_density(p, end);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * force_density(p, t + i * h);
  return sum * h / 3.0;
}

TEST(ForceDistributionModel, TailIntegralMatchesQuadrature) {
  const ForceDistributionParameters sets[] = {
      {1.12, 0.54, 33.0, 1.0},   // Table 1, mu = 1e-4
      {1.5, 0.59, 3.1, 1.21},    // Table 1, Blair et al. 2001
      {1.0, 0.9, 1e-4, 1.0},     // a very wide hole: exercises erfcx's asymptotic branch (z = 50)
      {1.0, -0.5, 2.0, 0.7},     // a bump instead of a hole
  };
  for (const ForceDistributionParameters& p : sets) {
    for (const double t : {0.0, 0.3, 1.0, 4.0}) {
      SCOPED_TRACE("b = " + std::to_string(p.b) + ", c = " + std::to_string(p.c) + ", t = " + std::to_string(t));
      const double expected = simpson_tail(p, t);
      EXPECT_NEAR(force_tail_integral(p, t), expected, 1e-9 * expected);
    }
  }
}

TEST(ForceDistributionModel, ExponentialGivesExponentialFraction) {
  // The paper after Eq. 4: b = 0 and beta = 1 give f = exp(-theta_CLM).
  const ForceDistributionParameters exponential{1.12, 0.0, 1.0, 1.0};
  for (const double t : {0.0, 0.5, 1.85, 10.0}) EXPECT_NEAR(frictional_fraction(exponential, t), std::exp(-t), 1e-15);
}

TEST(ForceDistributionModel, FractionIsOneAtZeroAndIndependentOfA) {
  const ForceDistributionParameters p{1.12, 0.54, 33.0, 1.0};
  ForceDistributionParameters scaled = p;
  scaled.a = 7.0;
  EXPECT_DOUBLE_EQ(frictional_fraction(p, 0.0), 1.0);
  EXPECT_NEAR(frictional_fraction(p, 0.8), frictional_fraction(scaled, 0.8), 1e-15);
}

TEST(ForceDistributionModel, RefusesDistributionsWithoutAFiniteIntegral) {
  EXPECT_THROW(check_integrable({1.0, 0.5, 1.0, 0.0}), std::invalid_argument);   // beta = 0
  EXPECT_THROW(check_integrable({1.0, 0.5, -1.0, 1.0}), std::invalid_argument);  // c < 0
  EXPECT_THROW(check_integrable({1.0, 1.5, 1.0, 1.0}), std::invalid_argument);   // P < 0 near 0
  EXPECT_NO_THROW(check_integrable({1.0, 0.0, -1.0, 1.0}));                       // c unused when b = 0
}

}  // namespace
}  // namespace thicket::analysis
