// The paper's fits on synthetic data with known parameters and seeded Gaussian noise: each
// recovers its parameters, and the errors it reports are the right size (pull_statistics.hpp).
#include "thicket/analysis/paper_fits.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "pull_statistics.hpp"
#include "thicket/analysis/errors.hpp"

namespace thicket::analysis {
namespace {
using testing::Check;
using testing::expect_calibrated;
using testing::expect_within_three_errors;
using testing::linear_grid;
using testing::log_grid;
using testing::pulls_over_realisations;

// Noisy observations y_i + N(0, sigma_i), and the sigma_i as the error column.
struct Noisy {
  std::vector<double> y;
  std::vector<double> error;
};
template <typename Truth, typename Sigma>
Noisy noisy(const std::vector<double>& x, Truth truth, Sigma sigma, std::mt19937& generator) {
  std::normal_distribution<double> unit(0.0, 1.0);
  Noisy data;
  for (const double xi : x) {
    const double s = sigma(truth(xi));
    data.y.push_back(truth(xi) + s * unit(generator));
    data.error.push_back(s);
  }
  return data;
}

// --- Eq. 1 -------------------------------------------------------------------------------------

constexpr double phi_J_true = 0.58;
constexpr double alpha_true = 0.9;
double viscosity_truth(double phi) { return alpha_true * std::pow(phi_J_true - phi, -2.0); }
double three_percent(double y) { return 0.03 * y; }

TEST(ViscosityFit, RecoversPhiJAndAlphaWithCalibratedErrors) {
  const std::vector<double> phi = linear_grid(0.50, 0.57, 12);
  const std::vector<Check> checks = {{"phi_J", phi_J_true}, {"alpha", alpha_true}};
  auto fit = [&](std::mt19937& generator) {
    const Noisy data = noisy(phi, viscosity_truth, three_percent, generator);
    const ViscosityFit result = fit_viscosity(phi, data.y, data.error);
    EXPECT_TRUE(result.exponent.fixed);
    EXPECT_EQ(result.exponent.value, -2.0);
    EXPECT_EQ(result.quality.dof, 10u);
    return std::vector<FittedValue>{result.phi_J, result.alpha};
  };
  std::mt19937 single(7u);
  expect_within_three_errors(checks, fit(single));
  expect_calibrated(checks, pulls_over_realisations(checks, fit));
}

TEST(ViscosityFit, WithoutErrorsScalesTheCovarianceByTheScatter) {
  // Constant absolute noise, no error column: the errors come from chi2/dof. Were they not scaled,
  // the pulls would have a standard deviation of 15 (the noise) instead of 1.
  const std::vector<double> phi = linear_grid(0.50, 0.57, 24);
  const std::vector<Check> checks = {{"phi_J", phi_J_true}, {"alpha", alpha_true}};
  auto fit = [&](std::mt19937& generator) {
    const Noisy data = noisy(phi, viscosity_truth, [](double) { return 15.0; }, generator);
    const ViscosityFit result = fit_viscosity(phi, data.y, {});
    EXPECT_FALSE(result.quality.errors_given);
    return std::vector<FittedValue>{result.phi_J, result.alpha};
  };
  expect_calibrated(checks, pulls_over_realisations(checks, fit));
}

TEST(ViscosityFit, FreeExponentRecoversAnExponentOtherThanTwo) {
  const double phi_J = 0.60, alpha = 0.5, p = -2.3;
  auto truth = [&](double x) { return alpha * std::pow(phi_J - x, p); };
  const std::vector<double> phi = linear_grid(0.45, 0.59, 16);
  const std::vector<Check> checks = {{"phi_J", phi_J}, {"alpha", alpha}, {"p", p}};
  auto fit = [&](std::mt19937& generator) {
    const Noisy data = noisy(phi, truth, three_percent, generator);
    const ViscosityFit result = fit_viscosity(phi, data.y, data.error, {.fixed_exponent = std::nullopt});
    EXPECT_FALSE(result.exponent.fixed);
    return std::vector<FittedValue>{result.phi_J, result.alpha, result.exponent};
  };
  std::mt19937 single(8u);
  expect_within_three_errors(checks, fit(single));
  expect_calibrated(checks, pulls_over_realisations(checks, fit));
}

TEST(ViscosityFit, PullCheckDetectsMisreportedErrors) {
  // The calibration check has power: errors stated twice the true noise give pulls of spread ~0.5.
  const std::vector<double> phi = linear_grid(0.50, 0.57, 12);
  const std::vector<Check> checks = {{"phi_J", phi_J_true}};
  auto fit = [&](std::mt19937& generator) {
    Noisy data = noisy(phi, viscosity_truth, three_percent, generator);
    for (double& e : data.error) e *= 2.0;
    return std::vector<FittedValue>{fit_viscosity(phi, data.y, data.error).phi_J};
  };
  const auto statistics = pulls_over_realisations(checks, fit);
  EXPECT_LT(statistics[0].standard_deviation, 0.6);
}

TEST(ViscosityFit, TooFewRowsIsAFitError) {
  const std::vector<double> phi = {0.5, 0.55};
  const std::vector<double> eta = {viscosity_truth(0.5), viscosity_truth(0.55)};
  EXPECT_THROW((void)fit_viscosity(phi, eta, {}), FitError);
}

// --- Z_J by extrapolation ----------------------------------------------------------------------

TEST(JammingContactsFit, ExtrapolatesTheLineInsideTheWindowOnly) {
  const double phi_J = 0.64, Z_J = 5.0, slope = 40.0;
  // Linear within 0.011 of phi_J, curved beyond: a fit that used those rows would miss Z_J by far.
  auto truth = [&](double phi) {
    const double distance = phi_J - phi;
    const double bend = distance > 0.011 ? 2000.0 * (distance - 0.011) * (distance - 0.011) : 0.0;
    return Z_J + slope * (phi - phi_J) - bend;
  };
  std::vector<double> phi;
  for (int k = 0; k < 40; ++k) phi.push_back(phi_J - 0.0015 - 0.001 * k);  // delta_phi 0.0015 .. 0.0405
  const std::vector<Check> checks = {{"Z_J", Z_J}, {"slope", slope}};
  auto fit = [&](std::mt19937& generator) {
    const Noisy data = noisy(phi, truth, [](double) { return 0.02; }, generator);
    const JammingContactsFit result = fit_jamming_contacts(phi, data.y, data.error, {.phi_J = phi_J});
    EXPECT_EQ(result.quality.rows, 10u);  // delta_phi 0.0015 .. 0.0105
    return std::vector<FittedValue>{result.Z_J, result.slope};
  };
  std::mt19937 single(9u);
  expect_within_three_errors(checks, fit(single));
  expect_calibrated(checks, pulls_over_realisations(checks, fit));
}

TEST(JammingContactsFit, CarriesTheErrorOfPhiJIntoZJ) {
  const double phi_J = 0.64;
  const std::vector<double> phi = {0.630, 0.632, 0.634, 0.636, 0.638};
  const std::vector<double> Z = {4.61, 4.68, 4.77, 4.83, 4.92};
  const JammingContactsFit alone = fit_jamming_contacts(phi, Z, {}, {.phi_J = phi_J});
  const JammingContactsFit carried = fit_jamming_contacts(phi, Z, {}, {.phi_J = phi_J, .phi_J_standard_error = 0.002});
  // Z_J(phi_J) moves along the fitted line: d Z_J = slope d phi_J, independent of the scatter.
  EXPECT_NEAR(carried.Z_J.standard_error,
              std::hypot(alone.Z_J.standard_error, alone.slope.value * 0.002), 1e-12);
  EXPECT_DOUBLE_EQ(carried.Z_J.value, alone.Z_J.value);
}

TEST(JammingContactsFit, FewerThanThreeRowsInTheWindowIsAFitError) {
  const std::vector<double> phi = {0.60, 0.61, 0.635, 0.637};
  const std::vector<double> Z = {4.0, 4.2, 4.8, 4.9};
  EXPECT_THROW((void)fit_jamming_contacts(phi, Z, {}, {.phi_J = 0.64}), FitError);
}

// --- Eq. 2 -------------------------------------------------------------------------------------

TEST(JammingRelationFit, RecoversQ) {
  const double q = 1.676;  // the paper's value
  const std::vector<double> Z_J = linear_grid(4.0, 6.2, 12);
  const std::vector<Check> checks = {{"q", q}};
  auto fit = [&](std::mt19937& generator) {
    const Noisy data = noisy(Z_J, [&](double Z) { return Z / (Z + 2.0 * q); }, [](double) { return 0.002; }, generator);
    return std::vector<FittedValue>{fit_jamming_relation(data.y, Z_J, data.error).q};
  };
  std::mt19937 single(10u);
  expect_within_three_errors(checks, fit(single));
  expect_calibrated(checks, pulls_over_realisations(checks, fit));
}

// --- the contact deficit -----------------------------------------------------------------------

TEST(ContactDeficitFit, RecoversExponentAndPrefactor) {
  const double n = 0.96, prefactor = 8.0;
  const std::vector<double> delta_phi = log_grid(1e-3, 0.05, 15);
  const std::vector<Check> checks = {{"n", n}, {"prefactor", prefactor}};
  auto fit = [&](std::mt19937& generator) {
    const Noisy data = noisy(delta_phi, [&](double x) { return prefactor * std::pow(x, n); },
                             [](double y) { return 0.05 * y; }, generator);
    const ContactDeficitFit result = fit_contact_deficit(delta_phi, data.y, data.error);
    return std::vector<FittedValue>{result.n, result.prefactor};
  };
  std::mt19937 single(11u);
  expect_within_three_errors(checks, fit(single));
  expect_calibrated(checks, pulls_over_realisations(checks, fit));
}

TEST(ContactDeficitFit, RangeOptionsSeparateThePapersTwoRegimes) {
  // Fig. 3: n ~ 1 below delta_phi ~ 0.06 and n ~ 0.3 above, continuous at the crossover.
  const double crossover = 0.06, low_n = 0.96, high_n = 0.32, prefactor = 8.0;
  auto truth = [&](double x) {
    const double at_crossover = prefactor * std::pow(crossover, low_n);
    return x <= crossover ? prefactor * std::pow(x, low_n) : at_crossover * std::pow(x / crossover, high_n);
  };
  std::vector<double> delta_phi = log_grid(1e-3, 0.055, 14);
  for (const double x : log_grid(0.065, 0.3, 10)) delta_phi.push_back(x);
  std::mt19937 generator(12u);
  const Noisy data = noisy(delta_phi, truth, [](double y) { return 0.02 * y; }, generator);
  const ContactDeficitFit low = fit_contact_deficit(delta_phi, data.y, data.error, {.max_delta_phi = crossover});
  const ContactDeficitFit high = fit_contact_deficit(delta_phi, data.y, data.error, {.min_delta_phi = crossover});
  EXPECT_EQ(low.quality.rows, 14u);
  EXPECT_EQ(high.quality.rows, 10u);
  EXPECT_LT(std::abs(low.n.value - low_n), 3.0 * low.n.standard_error);
  EXPECT_LT(std::abs(high.n.value - high_n), 3.0 * high.n.standard_error);
  // Over both regimes one power law is far from either exponent.
  const ContactDeficitFit both = fit_contact_deficit(delta_phi, data.y, data.error);
  EXPECT_GT(std::abs(both.n.value - low_n), 10.0 * both.n.standard_error);
}

// --- Eq. 3 -------------------------------------------------------------------------------------

struct Table1Row {
  const char* name;
  ForceDistributionParameters p;
};

class ForceDistributionFitTable1 : public ::testing::TestWithParam<Table1Row> {};

TEST_P(ForceDistributionFitTable1, RecoversTheParameters) {
  const ForceDistributionParameters truth = GetParam().p;
  const std::vector<double> theta = linear_grid(0.025, 4.975, 100);
  const std::vector<Check> checks = {{"a", truth.a}, {"b", truth.b}, {"c", truth.c}, {"beta", truth.beta}};
  auto fit = [&](std::mt19937& generator) {
    // 2% relative plus a floor, as for histogram bins with few counts in the tail.
    const Noisy data = noisy(theta, [&](double t) { return force_density(truth, t); },
                             [](double y) { return 0.02 * y + 0.002; }, generator);
    const ForceDistributionFit result = fit_force_distribution(theta, data.y, data.error);
    return std::vector<FittedValue>{result.a, result.b, result.c, result.beta};
  };
  std::mt19937 single(13u);
  expect_within_three_errors(checks, fit(single));
  expect_calibrated(checks, pulls_over_realisations(checks, fit));
}

INSTANTIATE_TEST_SUITE_P(Table1, ForceDistributionFitTable1,
                         ::testing::Values(Table1Row{"mu_1e-4", {1.12, 0.54, 33.0, 1.0}},
                                           Table1Row{"Blair2001", {1.5, 0.59, 3.1, 1.21}}),
                         [](const ::testing::TestParamInfo<Table1Row>& param_info) {
                           std::string name = param_info.param.name;
                           for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) != 0 ? ch : '_';
                           return name;
                         });

TEST(ForceDistributionFit, PureExponentialHoldsBAtZero) {
  // Table 1, mu -> infinity: a = 1.12, b = 0, beta = 1.0.
  const ForceDistributionParameters truth{1.12, 0.0, 1.0, 1.0};
  const std::vector<double> theta = linear_grid(0.05, 4.95, 50);
  const std::vector<Check> checks = {{"a", truth.a}, {"beta", truth.beta}};
  auto fit = [&](std::mt19937& generator) {
    const Noisy data = noisy(theta, [&](double t) { return force_density(truth, t); },
                             [](double y) { return 0.02 * y + 0.002; }, generator);
    const ForceDistributionFit result = fit_force_distribution(theta, data.y, data.error, {.pure_exponential = true});
    EXPECT_TRUE(result.b.fixed);
    EXPECT_EQ(result.b.value, 0.0);
    return std::vector<FittedValue>{result.a, result.beta};
  };
  expect_calibrated(checks, pulls_over_realisations(checks, fit));
}

TEST(ForceDistributionFit, DipKeepsBInItsRangeOrAtItsBound) {
  const std::vector<double> theta = linear_grid(0.025, 4.975, 100);
  std::mt19937 generator(21u);
  const auto noise = [](double y) { return 0.02 * y + 0.002; };
  // A dip (Table 1, mu = 1e-4): the same fit with and without the range.
  const ForceDistributionParameters dip{1.12, 0.54, 33.0, 1.0};
  const Noisy dipped = noisy(theta, [&](double t) { return force_density(dip, t); }, noise, generator);
  const ForceDistributionFit free_fit = fit_force_distribution(theta, dipped.y, dipped.error);
  const ForceDistributionFit ranged = fit_force_distribution(theta, dipped.y, dipped.error, {.dip = true});
  EXPECT_FALSE(ranged.at_bound);
  EXPECT_NEAR(ranged.b.value, free_fit.b.value, 1e-9);
  EXPECT_NEAR(ranged.c.value, free_fit.c.value, 1e-6);
  // A hump at small theta (b < 0): unconstrained the fit finds it; with the range the best fit
  // lies at b = 0, which is the pure exponential fit, flagged as at the bound.
  const ForceDistributionParameters hump{0.8, -0.6, 4.0, 1.2};
  const Noisy humped = noisy(theta, [&](double t) { return force_density(hump, t); }, noise, generator);
  const ForceDistributionFit found = fit_force_distribution(theta, humped.y, humped.error);
  EXPECT_LT(std::abs(found.b.value - hump.b), 3.0 * found.b.standard_error);
  const ForceDistributionFit bounded = fit_force_distribution(theta, humped.y, humped.error, {.dip = true});
  const ForceDistributionFit exponential =
      fit_force_distribution(theta, humped.y, humped.error, {.pure_exponential = true});
  EXPECT_TRUE(bounded.at_bound);
  EXPECT_TRUE(bounded.b.fixed);
  EXPECT_EQ(bounded.b.value, 0.0);
  EXPECT_EQ(bounded.a.value, exponential.a.value);
  EXPECT_EQ(bounded.beta.value, exponential.beta.value);
  EXPECT_GT(bounded.quality.chi2, found.quality.chi2);
  EXPECT_THROW((void)fit_force_distribution(theta, humped.y, humped.error, {.pure_exponential = true, .dip = true}),
               std::invalid_argument);
}

// --- Eq. 4 -------------------------------------------------------------------------------------

TEST(FrictionalFractionFit, RecoversAlphaWithTheLowMuDistribution) {
  const ForceDistributionParameters distribution{1.12, 0.54, 33.0, 1.0};  // Table 1, mu = 1e-4
  const double alpha = 1.85, sigma_star = 2.0;  // the paper's alpha
  const std::vector<double> sigma = log_grid(0.2, 200.0, 20);
  const std::vector<Check> checks = {{"alpha", alpha}};
  auto fit = [&](std::mt19937& generator) {
    const Noisy data = noisy(sigma, [&](double s) { return frictional_fraction(distribution, alpha * sigma_star / s); },
                             [](double) { return 0.01; }, generator);
    return std::vector<FittedValue>{fit_frictional_fraction(sigma, data.y, data.error, {distribution, sigma_star}).alpha};
  };
  std::mt19937 single(14u);
  expect_within_three_errors(checks, fit(single));
  expect_calibrated(checks, pulls_over_realisations(checks, fit));
}

TEST(FrictionalFractionFit, ExponentialDistributionGivesTheExponentialForm) {
  // b = 0, beta = 1: f = exp(-alpha sigma*/sigma) (the paper, after Eq. 4); exact data, so alpha exactly.
  const ForceDistributionParameters distribution{1.12, 0.0, 1.0, 1.0};
  const std::vector<double> sigma = log_grid(0.1, 100.0, 12);
  std::vector<double> f;
  for (const double s : sigma) f.push_back(std::exp(-1.85 / s));
  const FrictionalFractionFit result = fit_frictional_fraction(sigma, f, {}, {distribution, 1.0});
  EXPECT_NEAR(result.alpha.value, 1.85, 1e-9);
}

TEST(FrictionalFractionFit, NoRowBetweenZeroAndOneIsAFitError) {
  const std::vector<double> sigma = {1.0, 2.0, 3.0};
  const std::vector<double> f = {0.0, 1.0, 1.0};
  EXPECT_THROW((void)fit_frictional_fraction(sigma, f, {}, {{1.0, 0.0, 1.0, 1.0}, 1.0}), FitError);
}

}  // namespace
}  // namespace thicket::analysis
