#include "thicket/analysis/paper_models.hpp"

#include <cmath>

namespace thicket::analysis {

CurveModel viscosity_model(std::optional<double> fixed_exponent, double largest_phi) {
  CurveModel model;
  model.parameter_names = {"phi_J", "alpha"};
  if (!fixed_exponent) model.parameter_names.emplace_back("p");
  auto exponent = [fixed_exponent](const Eigen::VectorXd& p) { return fixed_exponent ? *fixed_exponent : p[2]; };
  model.value = [exponent](double phi, const Eigen::VectorXd& p) { return p[1] * std::pow(p[0] - phi, exponent(p)); };
  model.gradient = [exponent](double phi, const Eigen::VectorXd& p) {
    const double distance = p[0] - phi;
    const double power = exponent(p);
    const double eta = p[1] * std::pow(distance, power);
    Eigen::VectorXd g(p.size());
    g[0] = eta * power / distance;
    g[1] = eta / p[1];
    if (p.size() > 2) g[2] = eta * std::log(distance);
    return g;
  };
  model.admissible = [largest_phi](const Eigen::VectorXd& p) { return p[0] > largest_phi && p[1] > 0.0; };
  return model;
}

CurveModel jamming_line_model(double phi_J) {
  CurveModel model;
  model.parameter_names = {"Z_J", "slope"};
  model.value = [phi_J](double phi, const Eigen::VectorXd& p) { return p[0] + p[1] * (phi - phi_J); };
  model.gradient = [phi_J](double phi, const Eigen::VectorXd&) {
    Eigen::VectorXd g(2);
    g << 1.0, phi - phi_J;
    return g;
  };
  return model;
}

CurveModel jamming_relation_model(double smallest_Z) {
  CurveModel model;
  model.parameter_names = {"q"};
  model.value = [](double Z, const Eigen::VectorXd& p) { return Z / (Z + 2.0 * p[0]); };
  model.gradient = [](double Z, const Eigen::VectorXd& p) {
    const double denominator = Z + 2.0 * p[0];
    Eigen::VectorXd g(1);
    g[0] = -2.0 * Z / (denominator * denominator);
    return g;
  };
  model.admissible = [smallest_Z](const Eigen::VectorXd& p) { return smallest_Z + 2.0 * p[0] > 0.0; };
  return model;
}

CurveModel power_law_model() {
  CurveModel model;
  model.parameter_names = {"n", "prefactor"};
  model.value = [](double x, const Eigen::VectorXd& p) { return p[1] * std::pow(x, p[0]); };
  model.gradient = [](double x, const Eigen::VectorXd& p) {
    const double power = std::pow(x, p[0]);
    Eigen::VectorXd g(2);
    g << p[1] * power * std::log(x), power;
    return g;
  };
  return model;
}

CurveModel force_distribution_model(bool pure_exponential) {
  CurveModel model;
  if (pure_exponential) {
    model.parameter_names = {"a", "beta"};
    model.value = [](double theta, const Eigen::VectorXd& p) { return p[0] * std::exp(-p[1] * theta); };
    model.gradient = [](double theta, const Eigen::VectorXd& p) {
      const double tail = std::exp(-p[1] * theta);
      Eigen::VectorXd g(2);
      g << tail, -theta * p[0] * tail;
      return g;
    };
    return model;
  }
  model.parameter_names = {"a", "b", "c", "beta"};
  model.value = [](double theta, const Eigen::VectorXd& p) {
    return force_density({p[0], p[1], p[2], p[3]}, theta);
  };
  model.gradient = [](double theta, const Eigen::VectorXd& p) {
    const double tail = std::exp(-p[3] * theta);
    const double hole = std::exp(-p[2] * theta * theta);
    Eigen::VectorXd g(4);
    g[0] = (1.0 - p[1] * hole) * tail;
    g[1] = -p[0] * hole * tail;
    g[2] = p[0] * p[1] * theta * theta * hole * tail;
    g[3] = -theta * p[0] * (1.0 - p[1] * hole) * tail;
    return g;
  };
  model.admissible = [](const Eigen::VectorXd& p) { return p[2] > 0.0; };
  return model;
}

CurveModel frictional_fraction_model(const ForceDistributionParameters& distribution, double sigma_star) {
  CurveModel model;
  model.parameter_names = {"alpha"};
  model.value = [distribution, sigma_star](double sigma, const Eigen::VectorXd& p) {
    return frictional_fraction(distribution, p[0] * sigma_star / sigma);
  };
  // d f / d alpha = -P(theta_CLM) / integral_0^inf P * d theta_CLM / d alpha
  model.gradient = [distribution, sigma_star](double sigma, const Eigen::VectorXd& p) {
    const double ratio = sigma_star / sigma;
    Eigen::VectorXd g(1);
    g[0] = -force_density(distribution, p[0] * ratio) / force_tail_integral(distribution, 0.0) * ratio;
    return g;
  };
  model.admissible = [](const Eigen::VectorXd& p) { return p[0] > 0.0; };
  return model;
}

}  // namespace thicket::analysis
