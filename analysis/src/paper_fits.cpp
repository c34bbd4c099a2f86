#include "thicket/analysis/paper_fits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "thicket/analysis/errors.hpp"
#include "thicket/analysis/least_squares.hpp"
#include "thicket/analysis/paper_models.hpp"

namespace thicket::analysis {
namespace {

void check_columns(std::span<const double> x, std::span<const double> y, std::span<const double> error,
                   const char* fit) {
  if (x.size() != y.size() || (!error.empty() && error.size() != x.size())) {
    throw std::invalid_argument(std::string(fit) + ": the columns have different lengths");
  }
  for (const double e : error) {
    if (!(e > 0.0 && std::isfinite(e))) throw std::invalid_argument(std::string(fit) + ": every error must be > 0");
  }
}

// The rows whose x satisfies `keep`, with their errors if there are any.
template <typename Keep>
CurveData select_rows(std::span<const double> x, std::span<const double> y, std::span<const double> error, Keep keep) {
  CurveData data;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!keep(x[i])) continue;
    data.x.push_back(x[i]);
    data.y.push_back(y[i]);
    if (!error.empty()) data.error.push_back(error[i]);
  }
  return data;
}

CurveData all_rows(std::span<const double> x, std::span<const double> y, std::span<const double> error) {
  return select_rows(x, y, error, [](double) { return true; });
}

FittedValue fitted(const LeastSquaresFit& fit, Eigen::Index i) {
  return {fit.parameters[i], fit.standard_errors[i], false};
}

FitQuality quality_of(const LeastSquaresFit& fit, const CurveData& data) {
  return {data.x.size(), fit.chi2, fit.dof, fit.errors_given};
}

double weight(const CurveData& data, std::size_t i) {
  return data.error.empty() ? 1.0 : 1.0 / (data.error[i] * data.error[i]);
}

// Weighted straight line y = intercept + slope x, the linearised starting points below.
struct Line {
  double intercept = 0.0;
  double slope = 0.0;
};
Line weighted_line(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& w) {
  double sw = 0.0, sx = 0.0, sy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sw += w[i];
    sx += w[i] * x[i];
    sy += w[i] * y[i];
  }
  const double mx = sx / sw;
  const double my = sy / sw;
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += w[i] * (x[i] - mx) * (x[i] - mx);
    sxy += w[i] * (x[i] - mx) * (y[i] - my);
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  return {my - slope * mx, slope};
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The amplitude minimising sum w (y - A g)^2 for fixed shape g: A = sum w y g / sum w g^2.
double best_amplitude(const CurveData& data, const std::vector<double>& shape) {
  double numerator = 0.0, denominator = 0.0;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    numerator += weight(data, i) * data.y[i] * shape[i];
    denominator += weight(data, i) * shape[i] * shape[i];
  }
  return numerator / denominator;
}

// Starting point for Eq. 1: eta^(1/p) = alpha^(1/p) (phi_J - phi) is a straight line in phi.
Eigen::VectorXd viscosity_start(const CurveData& data, double p, double largest_phi, double smallest_phi) {
  std::vector<double> linearised(data.y.size());
  std::vector<double> w(data.y.size());
  for (std::size_t i = 0; i < data.y.size(); ++i) {
    linearised[i] = std::pow(data.y[i], 1.0 / p);
    // d(eta^(1/p)) = eta^(1/p) / (p eta) d eta
    const double error = data.error.empty() ? 1.0 : std::abs(linearised[i] / (p * data.y[i])) * data.error[i];
    w[i] = 1.0 / (error * error);
  }
  const Line line = weighted_line(data.x, linearised, w);
  double phi_J = line.slope < 0.0 ? -line.intercept / line.slope : 0.0;
  if (!(phi_J > largest_phi)) phi_J = largest_phi + 0.1 * std::max(largest_phi - smallest_phi, 1e-3);
  std::vector<double> shape(data.x.size());
  for (std::size_t i = 0; i < data.x.size(); ++i) shape[i] = std::pow(phi_J - data.x[i], p);
  Eigen::VectorXd start(2);
  start << phi_J, best_amplitude(data, shape);
  return start;
}

}  // namespace

ViscosityFit fit_viscosity(std::span<const double> phi, std::span<const double> eta_s,
                           std::span<const double> eta_s_error, const ViscosityFitOptions& options) {
  check_columns(phi, eta_s, eta_s_error, "viscosity fit");
  if (phi.empty()) throw FitError("too few rows: 0");
  if (std::any_of(eta_s.begin(), eta_s.end(), [](double eta) { return !(eta > 0.0); })) {
    throw std::invalid_argument("viscosity fit: every eta_s must be > 0");
  }
  const CurveData data = all_rows(phi, eta_s, eta_s_error);
  const double largest_phi = *std::max_element(phi.begin(), phi.end());
  const double smallest_phi = *std::min_element(phi.begin(), phi.end());
  const double start_exponent = options.fixed_exponent.value_or(-2.0);
  if (!(start_exponent < 0.0)) throw std::invalid_argument("viscosity fit: the exponent p must be < 0 (a divergence)");

  // p fixed (the paper's fit) first; with p free, start from it.
  const LeastSquaresFit fixed_fit = fit_curve(viscosity_model(start_exponent, largest_phi), data,
                                          viscosity_start(data, start_exponent, largest_phi, smallest_phi));
  ViscosityFit result;
  if (options.fixed_exponent) {
    result.phi_J = fitted(fixed_fit, 0);
    result.alpha = fitted(fixed_fit, 1);
    result.exponent = {start_exponent, 0.0, true};
    result.quality = quality_of(fixed_fit, data);
    return result;
  }
  Eigen::VectorXd start(3);
  start << fixed_fit.parameters[0], fixed_fit.parameters[1], start_exponent;
  const LeastSquaresFit free_fit = fit_curve(viscosity_model(std::nullopt, largest_phi), data, start);
  result.phi_J = fitted(free_fit, 0);
  result.alpha = fitted(free_fit, 1);
  result.exponent = fitted(free_fit, 2);
  result.quality = quality_of(free_fit, data);
  return result;
}

JammingContactsFit fit_jamming_contacts(std::span<const double> phi, std::span<const double> Z,
                                        std::span<const double> Z_error, const JammingContactsOptions& options) {
  check_columns(phi, Z, Z_error, "jamming-contacts fit");
  if (!(options.window > 0.0)) throw std::invalid_argument("jamming-contacts fit: the window must be > 0");
  if (!(options.phi_J_standard_error >= 0.0)) throw std::invalid_argument("jamming-contacts fit: stderr(phi_J) must be >= 0");
  const double phi_J = options.phi_J;
  const CurveData data = select_rows(phi, Z, Z_error, [&](double x) { return phi_J - x <= options.window; });
  if (data.x.size() < 3) {
    throw FitError("too few rows with phi_J - phi <= " + std::to_string(options.window) + ": " +
                   std::to_string(data.x.size()) + ", need at least 3 for a line with an error");
  }
  Eigen::VectorXd start(2);
  start << data.y.front(), 0.0;
  const LeastSquaresFit fit = fit_curve(jamming_line_model(phi_J), data, start);
  JammingContactsFit result;
  result.Z_J = fitted(fit, 0);
  result.slope = fitted(fit, 1);
  // Z_J = the line at phi_J, so an error d phi_J moves it by slope * d phi_J (independent of the scatter).
  const double carried = fit.parameters[1] * options.phi_J_standard_error;
  result.Z_J.standard_error = std::hypot(result.Z_J.standard_error, carried);
  result.quality = quality_of(fit, data);
  return result;
}

JammingRelationFit fit_jamming_relation(std::span<const double> phi_J, std::span<const double> Z_J,
                                        std::span<const double> phi_J_error) {
  check_columns(Z_J, phi_J, phi_J_error, "jamming-relation fit");
  if (Z_J.empty()) throw FitError("too few rows: 0");
  std::vector<double> estimates;
  for (std::size_t i = 0; i < Z_J.size(); ++i) {
    if (!(Z_J[i] > 0.0) || !(phi_J[i] > 0.0 && phi_J[i] < 1.0)) {
      throw std::invalid_argument("jamming-relation fit: needs Z_J > 0 and 0 < phi_J < 1 in every row");
    }
    estimates.push_back(Z_J[i] * (1.0 - phi_J[i]) / (2.0 * phi_J[i]));  // Eq. 2 solved for q, row by row
  }
  const CurveData data = all_rows(Z_J, phi_J, phi_J_error);
  Eigen::VectorXd start(1);
  start << median(estimates);
  const LeastSquaresFit fit = fit_curve(jamming_relation_model(*std::min_element(Z_J.begin(), Z_J.end())), data, start);
  return {fitted(fit, 0), quality_of(fit, data)};
}

ContactDeficitFit fit_contact_deficit(std::span<const double> delta_phi, std::span<const double> delta_Z,
                                      std::span<const double> delta_Z_error, const ContactDeficitOptions& options) {
  check_columns(delta_phi, delta_Z, delta_Z_error, "contact-deficit fit");
  if (std::any_of(delta_phi.begin(), delta_phi.end(), [](double x) { return !(x > 0.0); })) {
    throw std::invalid_argument("contact-deficit fit: every delta_phi must be > 0 (a power law of it)");
  }
  if (!(options.min_delta_phi <= options.max_delta_phi)) {
    throw std::invalid_argument("contact-deficit fit: min delta_phi is above max delta_phi");
  }
  const CurveData data = select_rows(delta_phi, delta_Z, delta_Z_error, [&](double x) {
    return x >= options.min_delta_phi && x <= options.max_delta_phi;
  });
  if (data.x.size() < 3) {
    throw FitError("too few rows in the delta_phi range: " + std::to_string(data.x.size()) + ", need at least 3");
  }
  // Start: a straight line in log-log through the rows with delta_Z > 0.
  std::vector<double> log_x, log_y, w;
  for (std::size_t i = 0; i < data.x.size(); ++i) {
    if (!(data.y[i] > 0.0)) continue;
    log_x.push_back(std::log(data.x[i]));
    log_y.push_back(std::log(data.y[i]));
    // d ln y = dy / y
    w.push_back(data.error.empty() ? 1.0 : data.y[i] * data.y[i] * weight(data, i));
  }
  Eigen::VectorXd start(2);
  if (log_x.size() >= 2) {
    const Line line = weighted_line(log_x, log_y, w);
    start << line.slope, std::exp(line.intercept);
  } else {
    start << 1.0, 1.0;
  }
  const LeastSquaresFit fit = fit_curve(power_law_model(), data, start);
  return {fitted(fit, 0), fitted(fit, 1), quality_of(fit, data)};
}

ForceDistributionFit fit_force_distribution(std::span<const double> theta, std::span<const double> pdf,
                                            std::span<const double> pdf_error,
                                            const ForceDistributionFitOptions& options) {
  check_columns(theta, pdf, pdf_error, "force-distribution fit");
  if (options.dip && options.pure_exponential) {
    throw std::invalid_argument("force-distribution fit: dip and pure_exponential exclude each other");
  }
  const CurveData data = all_rows(theta, pdf, pdf_error);
  ForceDistributionFit result;
  if (options.pure_exponential) {
    // Start: ln P = ln a - beta theta through the rows with P > 0.
    std::vector<double> x, log_y, w;
    for (std::size_t i = 0; i < data.x.size(); ++i) {
      if (!(data.y[i] > 0.0)) continue;
      x.push_back(data.x[i]);
      log_y.push_back(std::log(data.y[i]));
      w.push_back(data.error.empty() ? 1.0 : data.y[i] * data.y[i] * weight(data, i));
    }
    Eigen::VectorXd start(2);
    if (x.size() >= 2) {
      const Line line = weighted_line(x, log_y, w);
      start << std::exp(line.intercept), -line.slope;
    } else {
      start << 1.0, 1.0;
    }
    const LeastSquaresFit fit = fit_curve(force_distribution_model(true), data, start);
    result.a = fitted(fit, 0);
    result.b = {0.0, 0.0, true};
    result.c = {0.0, 0.0, true};
    result.beta = fitted(fit, 1);
    result.quality = quality_of(fit, data);
    return result;
  }
  // Start: for fixed (c, beta) Eq. 3 is linear in (a, a b), P = a e^{-beta theta} - (a b) e^{-c theta^2 - beta theta};
  // solve that on a grid of (c, beta) spanning Table 1 and beyond, and take the best point.
  Eigen::VectorXd start(4);
  double best_chi2 = std::numeric_limits<double>::infinity();
  const Eigen::Index n = static_cast<Eigen::Index>(data.x.size());
  Eigen::MatrixXd basis(n, 2);
  Eigen::VectorXd target(n);
  for (int ib = 0; ib <= 38; ++ib) {
    const double beta = 0.2 + 0.1 * ib;  // 0.2 .. 4
    for (int ic = 0; ic <= 40; ++ic) {
      const double c = std::pow(10.0, -1.0 + 0.1 * ic);  // 0.1 .. 1000
      for (Eigen::Index i = 0; i < n; ++i) {
        const double t = data.x[static_cast<std::size_t>(i)];
        const double root_w = std::sqrt(weight(data, static_cast<std::size_t>(i)));
        basis(i, 0) = root_w * std::exp(-beta * t);
        basis(i, 1) = -root_w * std::exp(-c * t * t - beta * t);
        target[i] = root_w * data.y[static_cast<std::size_t>(i)];
      }
      const Eigen::Vector2d amplitudes = basis.colPivHouseholderQr().solve(target);
      const double chi2 = (basis * amplitudes - target).squaredNorm();
      const double b = amplitudes[1] / amplitudes[0];
      if (amplitudes[0] > 0.0 && chi2 < best_chi2 && (!options.dip || (b >= 0.0 && b <= 1.0))) {
        best_chi2 = chi2;
        start << amplitudes[0], amplitudes[1] / amplitudes[0], c, beta;
      }
    }
  }
  if (!std::isfinite(best_chi2)) {
    throw FitError(options.dip ? "no starting point with a > 0 and 0 <= b <= 1 found for Eq. 3"
                               : "no starting point with a > 0 found for Eq. 3");
  }
  const auto at_lower_bound = [&] {
    ForceDistributionFit bound = fit_force_distribution(theta, pdf, pdf_error, {.pure_exponential = true});
    bound.at_bound = true;
    return bound;
  };
  std::optional<LeastSquaresFit> attempt;
  try {
    attempt = fit_curve(force_distribution_model(false), data, start);
  } catch (const FitError&) {
    // From a start inside 0 <= b <= 1, data whose minimum is outside it drive b to 0, where c is
    // undetermined and the minimiser stalls: the best fit in the range is then at b = 0.
    if (!options.dip) throw;
    return at_lower_bound();
  }
  const LeastSquaresFit& fit = *attempt;
  if (options.dip && fit.parameters[1] < 0.0) return at_lower_bound();
  if (options.dip && fit.parameters[1] > 1.0) {
    throw FitError("the Eq. 3 minimum has b > 1 (P < 0 at theta = 0); no dip-shaped fit");
  }
  result.a = fitted(fit, 0);
  result.b = fitted(fit, 1);
  result.c = fitted(fit, 2);
  result.beta = fitted(fit, 3);
  result.quality = quality_of(fit, data);
  return result;
}

FrictionalFractionFit fit_frictional_fraction(std::span<const double> sigma, std::span<const double> f,
                                              std::span<const double> f_error, const FrictionalFractionOptions& options) {
  check_columns(sigma, f, f_error, "frictional-fraction fit");
  check_integrable(options.distribution);
  if (!(options.sigma_star > 0.0)) throw std::invalid_argument("frictional-fraction fit: sigma* must be > 0");
  if (std::any_of(sigma.begin(), sigma.end(), [](double s) { return !(s > 0.0); })) {
    throw std::invalid_argument("frictional-fraction fit: every sigma must be > 0");
  }
  // Start: invert Eq. 4 row by row for theta_CLM (f falls monotonically from 1 at theta = 0, since
  // P >= 0), alpha_i = theta_CLM sigma / sigma*, and take the median.
  std::vector<double> estimates;
  for (std::size_t i = 0; i < sigma.size(); ++i) {
    if (!(f[i] > 0.0 && f[i] < 1.0)) continue;
    double low = 0.0;
    double high = 1.0;
    while (frictional_fraction(options.distribution, high) > f[i] && high < 1e6) high *= 2.0;
    for (int step = 0; step < 60; ++step) {
      const double middle = 0.5 * (low + high);
      (frictional_fraction(options.distribution, middle) > f[i] ? low : high) = middle;
    }
    estimates.push_back(0.5 * (low + high) * sigma[i] / options.sigma_star);
  }
  if (estimates.empty()) throw FitError("no row with 0 < f < 1: alpha is not determined");
  const CurveData data = all_rows(sigma, f, f_error);
  Eigen::VectorXd start(1);
  start << median(estimates);
  const LeastSquaresFit fit = fit_curve(frictional_fraction_model(options.distribution, options.sigma_star), data, start);
  return {fitted(fit, 0), quality_of(fit, data)};
}

}  // namespace thicket::analysis
