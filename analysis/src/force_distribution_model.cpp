#include "thicket/analysis/force_distribution_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace thicket::analysis {
namespace {

// erfcx(z) = exp(z^2) erfc(z) for z >= 0. Below z = 25 the product is formed directly (exp(625)
// and erfc(25) ~ 1e-274 are both within double range); above, the asymptotic series
// 1/(z sqrt(pi)) (1 - 1/(2z^2) + 3/(4z^4) - 15/(8z^6)), whose next term is < 105/(16 z^8) < 5e-11.
double scaled_erfc(double z) {
  constexpr double direct_limit = 25.0;
  if (z < direct_limit) return std::exp(z * z) * std::erfc(z);
  const double u = 1.0 / (2.0 * z * z);
  return (1.0 - u + 3.0 * u * u - 15.0 * u * u * u) / (z * std::sqrt(std::numbers::pi));
}

}  // namespace

void check_integrable(const ForceDistributionParameters& p) {
  if (!(p.beta > 0.0)) throw std::invalid_argument("P(theta) needs beta > 0 for its integral to exist, got " + std::to_string(p.beta));
  if (p.b != 0.0 && !(p.c > 0.0)) throw std::invalid_argument("P(theta) needs c > 0 when b != 0, got " + std::to_string(p.c));
  if (!(p.b <= 1.0)) throw std::invalid_argument("P(theta) is negative near theta = 0 when b > 1, got " + std::to_string(p.b));
  if (!(p.a > 0.0)) throw std::invalid_argument("P(theta) needs a > 0, got " + std::to_string(p.a));
}

double force_density(const ForceDistributionParameters& p, double theta) {
  return p.a * (1.0 - p.b * std::exp(-p.c * theta * theta)) * std::exp(-p.beta * theta);
}

double force_tail_integral(const ForceDistributionParameters& p, double t) {
  const double exponential_part = std::exp(-p.beta * t) / p.beta;
  if (p.b == 0.0) return p.a * exponential_part;
  const double root_c = std::sqrt(p.c);
  const double gaussian_part = 0.5 * std::sqrt(std::numbers::pi / p.c) * std::exp(-p.c * t * t - p.beta * t) *
                               scaled_erfc(root_c * t + p.beta / (2.0 * root_c));
  return p.a * (exponential_part - p.b * gaussian_part);
}

double frictional_fraction(const ForceDistributionParameters& p, double theta_clm) {
  return force_tail_integral(p, theta_clm) / force_tail_integral(p, 0.0);
}

}  // namespace thicket::analysis
