// The Levenberg-Marquardt wrapper against the closed-form weighted straight-line fit, and its refusals.
#include "thicket/analysis/least_squares.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "thicket/analysis/errors.hpp"

namespace thicket::analysis {
namespace {

CurveModel straight_line() {
  CurveModel model;
  model.parameter_names = {"intercept", "slope"};
  model.value = [](double x, const Eigen::VectorXd& p) { return p[0] + p[1] * x; };
  model.gradient = [](double x, const Eigen::VectorXd&) {
    Eigen::VectorXd g(2);
    g << 1.0, x;
    return g;
  };
  return model;
}

// Weighted least squares for a line in closed form (e.g. Numerical Recipes 15.2): with S = sum w,
// Sx = sum w x, Sxx = sum w x^2, Sy = sum w y, Sxy = sum w x y and D = S Sxx - Sx^2,
// intercept = (Sxx Sy - Sx Sxy) / D, slope = (S Sxy - Sx Sy) / D, var = Sxx / D and S / D.
struct LineSolution {
  double intercept, slope, intercept_variance, slope_variance, chi2;
};
LineSolution closed_form(const CurveData& data) {
  double S = 0, Sx = 0, Sxx = 0, Sy = 0, Sxy = 0;
  for (std::size_t i = 0; i < data.x.size(); ++i) {
    const double w = data.error.empty() ? 1.0 : 1.0 / (data.error[i] * data.error[i]);
    S += w;
    Sx += w * data.x[i];
    Sxx += w * data.x[i] * data.x[i];
    Sy += w * data.y[i];
    Sxy += w * data.x[i] * data.y[i];
  }
  const double D = S * Sxx - Sx * Sx;
  LineSolution s{(Sxx * Sy - Sx * Sxy) / D, (S * Sxy - Sx * Sy) / D, Sxx / D, S / D, 0.0};
  for (std::size_t i = 0; i < data.x.size(); ++i) {
    const double w = data.error.empty() ? 1.0 : 1.0 / (data.error[i] * data.error[i]);
    const double r = data.y[i] - s.intercept - s.slope * data.x[i];
    s.chi2 += w * r * r;
  }
  return s;
}

const CurveData line_data{{0.0, 1.0, 2.0, 3.0, 4.0, 5.0},
                          {1.1, 2.9, 5.2, 6.8, 9.1, 11.2},
                          {0.1, 0.2, 0.1, 0.3, 0.2, 0.4}};

TEST(LeastSquares, WeightedLineMatchesTheClosedForm) {
  const LineSolution expected = closed_form(line_data);
  const LeastSquaresFit fit = fit_curve(straight_line(), line_data, Eigen::Vector2d(0.0, 0.0));
  EXPECT_NEAR(fit.parameters[0], expected.intercept, 1e-10);
  EXPECT_NEAR(fit.parameters[1], expected.slope, 1e-10);
  EXPECT_NEAR(fit.covariance(0, 0), expected.intercept_variance, 1e-10 * expected.intercept_variance);
  EXPECT_NEAR(fit.covariance(1, 1), expected.slope_variance, 1e-10 * expected.slope_variance);
  EXPECT_NEAR(fit.chi2, expected.chi2, 1e-9 * expected.chi2);
  EXPECT_EQ(fit.dof, 4u);
  EXPECT_TRUE(fit.errors_given);
}

TEST(LeastSquares, WithoutErrorsTheCovarianceIsScaledByChi2PerDof) {
  CurveData data = line_data;
  data.error.clear();
  const LineSolution expected = closed_form(data);
  const LeastSquaresFit fit = fit_curve(straight_line(), data, Eigen::Vector2d(1.0, 1.0));
  const double scale = expected.chi2 / 4.0;
  EXPECT_FALSE(fit.errors_given);
  EXPECT_NEAR(fit.standard_errors[0], std::sqrt(expected.intercept_variance * scale), 1e-9);
  EXPECT_NEAR(fit.standard_errors[1], std::sqrt(expected.slope_variance * scale), 1e-9);
}

TEST(LeastSquares, TooFewRowsIsRefused) {
  const CurveData two{{0.0, 1.0}, {1.0, 2.0}, {}};
  try {
    (void)fit_curve(straight_line(), two, Eigen::Vector2d(0.0, 0.0));
    FAIL() << "expected FitError";
  } catch (const FitError& error) {
    EXPECT_EQ(std::string(error.what()), "too few rows: 2 for 2 parameters, need at least 3");
  }
}

TEST(LeastSquares, ParametersTheDataDoNotDetermineAreNamed) {
  // y = p0 p1 x: only the product is determined.
  CurveModel product;
  product.parameter_names = {"p0", "p1"};
  product.value = [](double x, const Eigen::VectorXd& p) { return p[0] * p[1] * x; };
  product.gradient = [](double x, const Eigen::VectorXd& p) {
    Eigen::VectorXd g(2);
    g << p[1] * x, p[0] * x;
    return g;
  };
  const CurveData data{{1.0, 2.0, 3.0, 4.0}, {2.0, 4.1, 5.9, 8.0}, {}};
  try {
    (void)fit_curve(product, data, Eigen::Vector2d(1.0, 1.0));
    FAIL() << "expected FitError";
  } catch (const FitError& error) {
    EXPECT_NE(std::string(error.what()).find("is not determined by the data"), std::string::npos) << error.what();
  }
}

TEST(LeastSquares, AMinimumAtInfinityIsAFitError) {
  // y = exp(-k x) against y = 0: chi2 falls for ever as k grows, there is no minimum.
  CurveModel decay;
  decay.parameter_names = {"k"};
  decay.value = [](double x, const Eigen::VectorXd& p) { return std::exp(-p[0] * x); };
  decay.gradient = [](double x, const Eigen::VectorXd& p) {
    Eigen::VectorXd g(1);
    g << -x * std::exp(-p[0] * x);
    return g;
  };
  const CurveData data{{1.0, 2.0, 3.0}, {0.0, 0.0, 0.0}, {}};
  EXPECT_THROW((void)fit_curve(decay, data, Eigen::VectorXd::Constant(1, 1.0)), FitError);
}

TEST(LeastSquares, StepsOutsideTheDomainAreRejected) {
  // y = sqrt(p - x) with the truth p = 5 just beyond the data: from p = 20 the first full step
  // lands inside the data (p < 4), where the model is undefined; the fit must still find p = 5.
  CurveModel root;
  root.parameter_names = {"p"};
  root.value = [](double x, const Eigen::VectorXd& p) { return std::sqrt(p[0] - x); };
  root.gradient = [](double x, const Eigen::VectorXd& p) {
    Eigen::VectorXd g(1);
    g << 0.5 / std::sqrt(p[0] - x);
    return g;
  };
  root.admissible = [](const Eigen::VectorXd& p) { return p[0] > 4.0; };
  CurveData data{{1.0, 2.0, 3.0, 4.0}, {}, {}};
  for (const double x : data.x) data.y.push_back(std::sqrt(5.0 - x));
  const LeastSquaresFit fit = fit_curve(root, data, Eigen::VectorXd::Constant(1, 20.0));
  EXPECT_NEAR(fit.parameters[0], 5.0, 1e-8);
  EXPECT_THROW((void)fit_curve(root, data, Eigen::VectorXd::Constant(1, 3.0)), FitError);  // start outside
}

TEST(LeastSquares, NonPositiveErrorsAreRefused) {
  CurveData data = line_data;
  data.error[2] = 0.0;
  EXPECT_THROW((void)fit_curve(straight_line(), data, Eigen::Vector2d(0.0, 0.0)), FitError);
}

}  // namespace
}  // namespace thicket::analysis
