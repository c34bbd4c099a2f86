#include "thicket/analysis/least_squares.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/SVD>
#include <unsupported/Eigen/NonLinearOptimization>

#include "thicket/analysis/errors.hpp"

namespace thicket::analysis {
namespace {

// A residual so large that any step landing there is rejected by the trust-region test
// (MINPACK's lmder keeps a step only if it lowers |r|); finite, so the norms stay defined.
constexpr double rejected_residual = 1e100;

// Weighted residuals r_i = (y_i - f(x_i; p)) / error_i in the functor form Eigen's
// NonLinearOptimization expects.
class WeightedResiduals {
 public:
  WeightedResiduals(const CurveModel& model, const CurveData& data) : model_(model), data_(data) {}

  [[nodiscard]] Eigen::Index inputs() const { return static_cast<Eigen::Index>(model_.parameter_names.size()); }
  [[nodiscard]] Eigen::Index values() const { return static_cast<Eigen::Index>(data_.x.size()); }

  [[nodiscard]] double weight(std::size_t i) const { return data_.error.empty() ? 1.0 : 1.0 / data_.error[i]; }

  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
    ++evaluations_;
    r.resize(values());
    if (model_.admissible && !model_.admissible(p)) {
      r.setConstant(rejected_residual);
      return 0;
    }
    for (std::size_t i = 0; i < data_.x.size(); ++i) {
      const double residual = (data_.y[i] - model_.value(data_.x[i], p)) * weight(i);
      r[static_cast<Eigen::Index>(i)] = std::isfinite(residual) ? residual : rejected_residual;
    }
    return 0;
  }

  // d r_i / d p_j = -(d f / d p_j) / error_i
  int df(const Eigen::VectorXd& p, Eigen::MatrixXd& jacobian) const {
    jacobian.resize(values(), inputs());
    for (std::size_t i = 0; i < data_.x.size(); ++i) {
      jacobian.row(static_cast<Eigen::Index>(i)) = -weight(i) * model_.gradient(data_.x[i], p).transpose();
    }
    return 0;
  }

  [[nodiscard]] std::size_t evaluations() const { return evaluations_; }

 private:
  const CurveModel& model_;
  const CurveData& data_;
  mutable std::size_t evaluations_ = 0;
};

std::string status_text(Eigen::LevenbergMarquardtSpace::Status status) {
  switch (status) {
    case Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation:
      return "the minimiser did not converge within its evaluation limit";
    case Eigen::LevenbergMarquardtSpace::ImproperInputParameters:
      return "the minimiser refused its input";
    default:
      return "the minimiser stopped with status " + std::to_string(static_cast<int>(status));
  }
}

bool converged(Eigen::LevenbergMarquardtSpace::Status status) {
  using namespace Eigen::LevenbergMarquardtSpace;
  // 1-4: a tolerance on chi2, on p or on the gradient was met. 6-8: the tolerance asked for is
  // below what double precision can resolve, i.e. no further improvement is possible: also a minimum.
  return status == RelativeReductionTooSmall || status == RelativeErrorTooSmall ||
         status == RelativeErrorAndReductionTooSmall || status == CosinusTooSmall || status == FtolTooSmall ||
         status == XtolTooSmall || status == GtolTooSmall;
}

void check_data(const CurveModel& model, const CurveData& data, const Eigen::VectorXd& initial) {
  const std::size_t parameters = model.parameter_names.size();
  if (static_cast<std::size_t>(initial.size()) != parameters || data.y.size() != data.x.size() ||
      (!data.error.empty() && data.error.size() != data.x.size())) {
    throw std::invalid_argument("fit_curve: inconsistent sizes of parameters, x, y and errors");
  }
  if (data.x.size() <= parameters) {
    throw FitError("too few rows: " + std::to_string(data.x.size()) + " for " + std::to_string(parameters) +
                   " parameters, need at least " + std::to_string(parameters + 1));
  }
  for (std::size_t i = 0; i < data.x.size(); ++i) {
    if (!std::isfinite(data.x[i]) || !std::isfinite(data.y[i])) throw FitError("row " + std::to_string(i + 1) + " is not finite");
    if (!data.error.empty() && !(data.error[i] > 0.0 && std::isfinite(data.error[i]))) {
      throw FitError("row " + std::to_string(i + 1) + ": the error must be a finite number > 0");
    }
  }
  if (model.admissible && !model.admissible(initial)) throw FitError("the starting point is outside the model's domain");
}

// (J^T W J)^-1 through the SVD of the column-scaled weighted Jacobian, so that parameters of very
// different size (c ~ 30 next to b ~ 0.5) do not pass for a rank deficiency.
Eigen::MatrixXd inverse_normal_matrix(const Eigen::MatrixXd& weighted_jacobian, const std::vector<std::string>& names) {
  const Eigen::VectorXd column_norms = weighted_jacobian.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < column_norms.size(); ++j) {
    if (!(column_norms[j] > 0.0)) {
      throw FitError("parameter '" + names[static_cast<std::size_t>(j)] + "' is not determined by the data (no row depends on it)");
    }
  }
  const Eigen::VectorXd scale = column_norms.cwiseInverse();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(weighted_jacobian * scale.asDiagonal(), Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  // Beyond a condition number of ~1e8 the errors would carry fewer than half the digits of a double.
  constexpr double smallest_singular_ratio = 1e-8;
  if (!(s[s.size() - 1] > smallest_singular_ratio * s[0])) {
    Eigen::Index worst = 0;
    svd.matrixV().col(s.size() - 1).cwiseAbs().maxCoeff(&worst);
    throw FitError("parameter '" + names[static_cast<std::size_t>(worst)] +
                   "' is not determined by the data (the fit's Jacobian is rank-deficient)");
  }
  const Eigen::MatrixXd& v = svd.matrixV();
  const Eigen::MatrixXd scaled_inverse = v * s.cwiseAbs2().cwiseInverse().asDiagonal() * v.transpose();
  return scale.asDiagonal() * scaled_inverse * scale.asDiagonal();
}

}  // namespace

LeastSquaresFit fit_curve(const CurveModel& model, const CurveData& data, const Eigen::VectorXd& initial) {
  check_data(model, data, initial);
  WeightedResiduals residuals(model, data);
  Eigen::VectorXd p = initial;
  Eigen::LevenbergMarquardt<WeightedResiduals> minimiser(residuals);
  // Tighter than the default sqrt(eps) ~ 1.5e-8 on p, so that the minimiser's own tolerance is
  // far below any statistical error it reports.
  minimiser.parameters.xtol = 1e-12;
  minimiser.parameters.ftol = 1e-12;
  minimiser.parameters.maxfev = 2000;
  const Eigen::LevenbergMarquardtSpace::Status status = minimiser.minimize(p);
  if (!converged(status)) throw FitError(status_text(status));

  Eigen::VectorXd r;
  residuals(p, r);
  if (!p.allFinite() || (model.admissible && !model.admissible(p)) || !(r.cwiseAbs().maxCoeff() < rejected_residual)) {
    throw FitError("the minimiser ended outside the model's domain");
  }
  Eigen::MatrixXd jacobian;
  residuals.df(p, jacobian);
  if (!jacobian.allFinite()) throw FitError("the model's gradient is not finite at the minimum");

  LeastSquaresFit fit;
  fit.parameters = p;
  fit.chi2 = r.squaredNorm();
  fit.dof = data.x.size() - model.parameter_names.size();
  fit.errors_given = !data.error.empty();
  fit.covariance = inverse_normal_matrix(jacobian, model.parameter_names);
  if (!fit.errors_given) fit.covariance *= fit.chi2 / static_cast<double>(fit.dof);
  fit.standard_errors = fit.covariance.diagonal().cwiseSqrt();
  fit.evaluations = residuals.evaluations();
  return fit;
}

}  // namespace thicket::analysis
