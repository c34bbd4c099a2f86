// The analytic gradients of the fitted curves against central finite differences.
#include "thicket/analysis/paper_models.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace thicket::analysis {
namespace {

// Central differences with step h_j = 1e-6 (1 + |p_j|): truncation error ~ h^2 f''' and rounding
// ~ eps f / h, both below 1e-8 relative for these smooth curves, hence the 1e-6 tolerance.
void expect_gradient_matches(const CurveModel& model, const Eigen::VectorXd& p, const std::vector<double>& xs) {
  for (const double x : xs) {
    const Eigen::VectorXd analytic = model.gradient(x, p);
    ASSERT_EQ(analytic.size(), p.size());
    for (Eigen::Index j = 0; j < p.size(); ++j) {
      const double h = 1e-6 * (1.0 + std::abs(p[j]));
      Eigen::VectorXd up = p, down = p;
      up[j] += h;
      down[j] -= h;
      const double numeric = (model.value(x, up) - model.value(x, down)) / (2.0 * h);
      SCOPED_TRACE(model.parameter_names[static_cast<std::size_t>(j)] + " at x = " + std::to_string(x));
      EXPECT_NEAR(analytic[j], numeric, 1e-6 * (std::abs(numeric) + std::abs(model.value(x, p)) + 1e-3));
    }
  }
}

Eigen::VectorXd vector(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double value : values) v[i++] = value;
  return v;
}

TEST(PaperModels, ViscosityGradients) {
  expect_gradient_matches(viscosity_model(-2.0, 0.57), vector({0.58, 0.9}), {0.50, 0.55, 0.57});
  expect_gradient_matches(viscosity_model(std::nullopt, 0.57), vector({0.60, 0.5, -2.3}), {0.45, 0.55, 0.59});
}

TEST(PaperModels, ViscosityAtTheFixedExponentIsEquationOne) {
  const CurveModel model = viscosity_model(-2.0, 0.57);
  const double distance = 0.58 - 0.56;  // not exactly 0.02 in binary
  EXPECT_NEAR(model.value(0.56, vector({0.58, 0.9})), 0.9 / (distance * distance), 1e-12 * 2250.0);
  EXPECT_FALSE(model.admissible(vector({0.565, 0.9})));  // phi_J inside the data
  EXPECT_FALSE(model.admissible(vector({0.6, -1.0})));
}

TEST(PaperModels, JammingLineGradients) {
  expect_gradient_matches(jamming_line_model(0.64), vector({5.0, 40.0}), {0.63, 0.635});
}

TEST(PaperModels, JammingRelationIsEquationTwo) {
  // With the Edwards value q = sqrt(3) and Z = 6 (isostatic frictionless): phi = 6 / (6 + 2 sqrt 3).
  const CurveModel model = jamming_relation_model(4.0);
  EXPECT_DOUBLE_EQ(model.value(6.0, vector({std::sqrt(3.0)})), 6.0 / (6.0 + 2.0 * std::sqrt(3.0)));
  expect_gradient_matches(model, vector({1.676}), {4.0, 5.0, 6.2});
}

TEST(PaperModels, PowerLawGradients) {
  expect_gradient_matches(power_law_model(), vector({0.96, 8.0}), {1e-3, 0.01, 0.3});
}

TEST(PaperModels, ForceDistributionGradients) {
  expect_gradient_matches(force_distribution_model(false), vector({1.12, 0.54, 33.0, 1.0}), {0.05, 0.2, 1.0, 3.0});
  expect_gradient_matches(force_distribution_model(false), vector({1.5, 0.59, 3.1, 1.21}), {0.05, 0.5, 2.0});
  expect_gradient_matches(force_distribution_model(true), vector({1.12, 1.0}), {0.05, 1.0, 4.0});
}

TEST(PaperModels, FrictionalFractionGradient) {
  const ForceDistributionParameters low_mu{1.12, 0.54, 33.0, 1.0};
  expect_gradient_matches(frictional_fraction_model(low_mu, 2.0), vector({1.85}), {0.5, 3.0, 50.0});
}

}  // namespace
}  // namespace thicket::analysis
