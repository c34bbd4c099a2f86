#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace thicket::analysis {

// A curve y = f(x; p) with its gradient in p. The fits here are all closed forms, so the
// gradients are analytic (tests/analysis checks each against finite differences).
struct CurveModel {
  std::vector<std::string> parameter_names;
  std::function<double(double x, const Eigen::VectorXd& p)> value;
  std::function<Eigen::VectorXd(double x, const Eigen::VectorXd& p)> gradient;
  // Parameters outside the model's domain (phi_J inside the data range, c <= 0, ...): the
  // minimiser treats a step there as a failed one and shortens it. Empty: all p admissible.
  std::function<bool(const Eigen::VectorXd& p)> admissible;
};

// Observations y_i at x_i, with their standard errors if known (`error` empty otherwise).
struct CurveData {
  std::vector<double> x;
  std::vector<double> y;
  std::vector<double> error;
};

struct LeastSquaresFit {
  Eigen::VectorXd parameters;
  // sqrt of the covariance's diagonal. The covariance is (J^T W J)^-1 with W = diag(1/error^2);
  // without errors W = 1 and the covariance is scaled by chi2/dof (the scatter about the fit
  // estimates the error of y, as in scipy's curve_fit and gnuplot's fit).
  Eigen::VectorXd standard_errors;
  Eigen::MatrixXd covariance;
  double chi2 = 0.0;  // sum of squared (weighted) residuals at the minimum
  std::size_t dof = 0;  // rows - parameters
  bool errors_given = false;
  std::size_t evaluations = 0;  // model evaluations of the whole data set, for diagnostics
};

// Weighted least squares by Levenberg-Marquardt (Eigen's port of MINPACK's lmder) from `initial`.
// Throws FitError if there are not more rows than parameters, the start is not admissible, the
// minimiser does not converge, or the data do not determine some parameter (rank-deficient J).
LeastSquaresFit fit_curve(const CurveModel& model, const CurveData& data, const Eigen::VectorXd& initial);

}  // namespace thicket::analysis
