#include "thicket/framework/accumulators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <random>

namespace thicket {
namespace {

TEST(BlockedMean, IndependentSamplesGiveTheNaiveError) {
  std::mt19937_64 generator(42);
  std::normal_distribution<double> normal(3.0, 2.0);
  BlockedMean mean;
  const int n = 4096;
  for (int k = 0; k < n; ++k) mean.add(normal(generator));
  EXPECT_NEAR(mean.mean(), 3.0, 4 * 2.0 / std::sqrt(n));
  // sigma / sqrt(n) = 0.03125; the blocked estimate of uncorrelated data has a relative
  // uncertainty of 1/sqrt(2(n-1)) at level 0 and grows with each level; 30% covers it.
  EXPECT_NEAR(mean.standard_error(), 2.0 / std::sqrt(n), 0.3 * 2.0 / std::sqrt(n));
}

TEST(BlockedMean, CorrelatedSamplesGiveTheLargerTrueError) {
  // AR(1) with coefficient rho: the standard error of the mean is larger than the naive one by
  // sqrt((1 + rho) / (1 - rho)) = 3 for rho = 0.8 (standard result for AR(1) processes).
  std::mt19937_64 generator(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double rho = 0.8;
  const int n = 1 << 16;
  BlockedMean mean;
  double x = 0.0;
  for (int k = 0; k < n; ++k) {
    x = rho * x + normal(generator);
    mean.add(x);
  }
  const double sigma = 1.0 / std::sqrt(1.0 - rho * rho);
  const double expected = sigma / std::sqrt(n) * std::sqrt((1 + rho) / (1 - rho));
  EXPECT_NEAR(mean.standard_error(), expected, 0.25 * expected);
  // And the naive estimate would have been three times too small: blocking matters.
  const auto& v = mean.values();
  const double m = mean.mean();
  double var = 0.0;
  for (double value : v) var += (value - m) * (value - m);
  const double naive = std::sqrt(var / (n - 1.0) / n);
  EXPECT_GT(mean.standard_error(), 2.0 * naive);
}

TEST(BlockedMean, TooFewSamplesHaveNoError) {
  BlockedMean mean;
  EXPECT_TRUE(std::isnan(mean.standard_error()));
  mean.add(1.0);
  EXPECT_TRUE(std::isnan(mean.standard_error()));
  mean.add(3.0);
  EXPECT_DOUBLE_EQ(mean.mean(), 2.0);
  EXPECT_DOUBLE_EQ(mean.standard_error(), 1.0);  // sqrt(var/(n-1)) with var = 1 (1/n normalised)
}

TEST(Histogram, LinearDensityIntegratesToOne) {
  Histogram h = Histogram::linear(0.0, 2.0, 4);
  for (double v : {0.1, 0.6, 0.7, 1.2, 1.9, 1.99}) h.add(v);
  EXPECT_EQ(h.counts(), (std::vector<double>{1, 2, 1, 2}));
  const auto d = h.density();
  double integral = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) integral += d[k] * (h.edges()[k + 1] - h.edges()[k]);
  EXPECT_NEAR(integral, 1.0, 1e-14);
}

TEST(Histogram, OutOfRangeValuesAreCountedApart) {
  Histogram h = Histogram::linear(0.0, 1.0, 2);
  h.add(-0.5);
  h.add(1.0);  // the upper edge is exclusive
  h.add(0.5);
  EXPECT_EQ(h.underflow(), 1.0);
  EXPECT_EQ(h.overflow(), 1.0);
  EXPECT_EQ(h.counts(), (std::vector<double>{0, 1}));
  EXPECT_DOUBLE_EQ(h.density()[1], 1.0 / (3.0 * 0.5));
}

TEST(Histogram, LogarithmicBinsHaveEqualRatios) {
  Histogram h = Histogram::logarithmic(0.01, 100.0, 4);
  EXPECT_NEAR(h.edges()[1], 0.1, 1e-15);
  EXPECT_NEAR(h.edges()[3], 10.0, 1e-12);
  h.add(0.05);
  h.add(0.1000001);  // just above an edge: the upper bin
  h.add(50.0);
  EXPECT_EQ(h.counts(), (std::vector<double>{1, 1, 0, 1}));
}

}  // namespace
}  // namespace thicket
