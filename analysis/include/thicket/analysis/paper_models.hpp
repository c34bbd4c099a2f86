#pragma once
#include <optional>

#include "thicket/analysis/force_distribution_model.hpp"
#include "thicket/analysis/least_squares.hpp"

namespace thicket::analysis {

// The curves the paper fits, as CurveModels with analytic gradients (used by paper_fits; public
// so that tests can check each gradient against finite differences).

// Eq. 1, x = phi: alpha (phi_J - phi)^p, parameters (phi_J, alpha) with p fixed, or (phi_J, alpha, p).
// Admissible: phi_J > largest_phi (the divergence lies beyond the data) and alpha > 0.
CurveModel viscosity_model(std::optional<double> fixed_exponent, double largest_phi);

// x = phi: Z_J + slope (phi - phi_J), parameters (Z_J, slope).
CurveModel jamming_line_model(double phi_J);

// Eq. 2, x = Z_J: Z_J / (Z_J + 2 q), parameter (q). Admissible: Z_J + 2 q > 0 for all Z_J >= smallest_Z.
CurveModel jamming_relation_model(double smallest_Z);

// x = delta_phi > 0: prefactor delta_phi^n, parameters (n, prefactor).
CurveModel power_law_model();

// Eq. 3, x = theta: parameters (a, b, c, beta), or (a, beta) with b = 0 when pure_exponential.
// Admissible: c > 0.
CurveModel force_distribution_model(bool pure_exponential);

// Eq. 4, x = sigma: f = frictional_fraction(distribution, alpha sigma_star / sigma), parameter
// (alpha). Admissible: alpha > 0.
CurveModel frictional_fraction_model(const ForceDistributionParameters& distribution, double sigma_star);

}  // namespace thicket::analysis
