#pragma once
// Calibration of fitted errors: over many noise realisations of synthetic data with known
// parameters, the pull (fit - truth) / stderr of a correctly reported error has mean 0 and
// standard deviation 1.
#include <cmath>
#include <cstddef>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "thicket/analysis/paper_fits.hpp"

namespace thicket::analysis::testing {

struct PullStatistics {
  double mean = 0.0;
  double standard_deviation = 0.0;
};

inline PullStatistics pull_statistics(const std::vector<double>& pulls) {
  double sum = 0.0;
  for (const double p : pulls) sum += p;
  const double mean = sum / static_cast<double>(pulls.size());
  double squares = 0.0;
  for (const double p : pulls) squares += (p - mean) * (p - mean);
  return {mean, std::sqrt(squares / static_cast<double>(pulls.size() - 1))};
}

// One fitted parameter against its true value.
struct Check {
  std::string name;
  double truth = 0.0;
};

// Fits `realisations` noisy data sets (one seeded generator for all, so the test is reproducible)
// and returns each parameter's pull statistics. `fit` draws a data set from the generator and
// returns the fitted values in the order of `checks`.
inline std::vector<PullStatistics> pulls_over_realisations(
    const std::vector<Check>& checks, const std::function<std::vector<FittedValue>(std::mt19937&)>& fit,
    int realisations = 200, unsigned seed = 20190401u) {
  std::mt19937 generator(seed);
  std::vector<std::vector<double>> pulls(checks.size());
  for (int r = 0; r < realisations; ++r) {
    const std::vector<FittedValue> values = fit(generator);
    for (std::size_t k = 0; k < checks.size(); ++k) {
      pulls[k].push_back((values[k].value - checks[k].truth) / values[k].standard_error);
    }
  }
  std::vector<PullStatistics> statistics;
  for (const auto& p : pulls) statistics.push_back(pull_statistics(p));
  return statistics;
}

// The acceptance band, for 200 realisations. The sample standard deviation of 200 unit normals
// has a spread of 1/sqrt(2 * 199) = 0.05, so [0.8, 1.25] is 4-5 of those on either side: it passes
// correct errors and fails errors off by 25% or more (a missing chi2/dof scaling, a wrong weight,
// a Jacobian off by a factor). The mean's spread is 1/sqrt(200) = 0.07; |mean| < 0.25 (3.5 of those)
// also allows for the small bias of a nonlinear fit at this noise.
inline void expect_calibrated(const std::vector<Check>& checks, const std::vector<PullStatistics>& statistics) {
  for (std::size_t k = 0; k < checks.size(); ++k) {
    SCOPED_TRACE(checks[k].name);
    // Printed so that a passing run shows how well calibrated the errors are, not only that they pass.
    std::cout << "  pulls of " << checks[k].name << ": mean " << statistics[k].mean << ", standard deviation "
              << statistics[k].standard_deviation << "\n";
    EXPECT_GT(statistics[k].standard_deviation, 0.8);
    EXPECT_LT(statistics[k].standard_deviation, 1.25);
    EXPECT_LT(std::abs(statistics[k].mean), 0.25);
  }
}

// One realisation (its own seed): each value within 3 of its reported standard errors of the truth.
inline void expect_within_three_errors(const std::vector<Check>& checks, const std::vector<FittedValue>& values) {
  for (std::size_t k = 0; k < checks.size(); ++k) {
    SCOPED_TRACE(checks[k].name);
    EXPECT_GT(values[k].standard_error, 0.0);
    EXPECT_LT(std::abs(values[k].value - checks[k].truth), 3.0 * values[k].standard_error);
  }
}

inline std::vector<double> linear_grid(double first, double last, int count) {
  std::vector<double> values;
  for (int i = 0; i < count; ++i) values.push_back(first + (last - first) * i / (count - 1));
  return values;
}

inline std::vector<double> log_grid(double first, double last, int count) {
  std::vector<double> values;
  for (int i = 0; i < count; ++i) values.push_back(first * std::pow(last / first, static_cast<double>(i) / (count - 1)));
  return values;
}

}  // namespace thicket::analysis::testing
