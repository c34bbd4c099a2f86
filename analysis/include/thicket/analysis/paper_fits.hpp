#pragma once
#include <cstddef>
#include <limits>
#include <optional>
#include <span>

#include "thicket/analysis/force_distribution_model.hpp"

namespace thicket::analysis {

// The fits of Radhakrishnan, Royer, Poon & Sun, "Force chains and networks: wet suspensions through
// dry granular eyes" (Eqs. 1-4). Each takes columns of numbers (an empty error column: errors
// unknown, estimated from the scatter) and returns its named parameters with standard errors;
// docs/fits.md gives the formulas and how the errors are computed. Each throws FitError when the
// fit cannot be made (FitError's message says why) and std::invalid_argument for inconsistent
// arguments (columns of different lengths, a non-positive error, an option out of range).

struct FittedValue {
  double value = 0.0;
  double standard_error = 0.0;  // 0 for a fixed value
  bool fixed = false;           // held at its value, not fitted
};

struct FitQuality {
  std::size_t rows = 0;  // rows the fit used
  double chi2 = 0.0;     // weighted when errors were given, plain sum of squares otherwise
  std::size_t dof = 0;
  bool errors_given = false;
};

// Eq. 1: eta_s = alpha (phi_J - phi)^p, p fixed at -2 as in the paper (Singh et al. 2018) or free.
struct ViscosityFitOptions {
  std::optional<double> fixed_exponent = -2.0;  // nullopt: fit p too
};
struct ViscosityFit {
  FittedValue phi_J;
  FittedValue alpha;
  FittedValue exponent;  // p
  FitQuality quality;
};
ViscosityFit fit_viscosity(std::span<const double> phi, std::span<const double> eta_s,
                           std::span<const double> eta_s_error, const ViscosityFitOptions& options = {});

// Z_J: Z linear in phi over phi_J - phi <= window (0.011 in the paper), extrapolated to phi_J:
// Z = Z_J + slope (phi - phi_J). phi_J comes from the viscosity fit; its error, if given, is carried
// into Z_J's (the line's value at phi_J moves by slope * d phi_J).
struct JammingContactsOptions {
  double phi_J = 0.0;
  double phi_J_standard_error = 0.0;
  double window = 0.011;
};
struct JammingContactsFit {
  FittedValue Z_J;
  FittedValue slope;  // dZ/dphi
  FitQuality quality;
};
JammingContactsFit fit_jamming_contacts(std::span<const double> phi, std::span<const double> Z,
                                        std::span<const double> Z_error, const JammingContactsOptions& options);

// Eq. 2 (Edwards-ensemble packings, Song et al. 2008): phi_J = Z_J / (Z_J + 2 q); the paper finds
// q = 1.676 against sqrt(3) for monodisperse spheres. Errors on phi_J only.
struct JammingRelationFit {
  FittedValue q;
  FitQuality quality;
};
JammingRelationFit fit_jamming_relation(std::span<const double> phi_J, std::span<const double> Z_J,
                                        std::span<const double> phi_J_error);

// The contact deficit Z_J - Z = prefactor (phi_J - phi)^n (Fig. 3: n ~ 0.96 below delta_phi ~ 0.06,
// n ~ 0.32 above), over min_delta_phi <= delta_phi <= max_delta_phi.
struct ContactDeficitOptions {
  double min_delta_phi = 0.0;
  double max_delta_phi = std::numeric_limits<double>::infinity();
};
struct ContactDeficitFit {
  FittedValue n;
  FittedValue prefactor;
  FitQuality quality;
};
ContactDeficitFit fit_contact_deficit(std::span<const double> delta_phi, std::span<const double> delta_Z,
                                      std::span<const double> delta_Z_error, const ContactDeficitOptions& options = {});

// Eq. 3: P(theta) = a (1 - b exp(-c theta^2)) exp(-beta theta); with pure_exponential, b = 0
// is held fixed (the high-mu limit of Table 1, where c is undetermined) and c is reported as fixed.
struct ForceDistributionFitOptions {
  bool pure_exponential = false;
  // Keep Eq. 3 a dip (0 <= b <= 1, as Table 1's values are): the fit starts from the best
  // grid point with b in [0, 1]; if the minimum it reaches has b < 0 (a hump at small theta),
  // the best fit in the range lies at its bound b = 0, the pure exponential, which is returned
  // with `at_bound` set. b > 1 (P < 0 at theta = 0) is a FitError.
  bool dip = false;
};
struct ForceDistributionFit {
  FittedValue a;
  FittedValue b;
  FittedValue c;
  FittedValue beta;
  FitQuality quality;
  bool at_bound = false;  // dip: the minimum left 0 <= b <= 1, so b is held at 0
  [[nodiscard]] ForceDistributionParameters parameters() const { return {a.value, b.value, c.value, beta.value}; }
};
ForceDistributionFit fit_force_distribution(std::span<const double> theta, std::span<const double> pdf,
                                            std::span<const double> pdf_error,
                                            const ForceDistributionFitOptions& options = {});

// Eq. 4: f(sigma) = integral_{theta_CLM}^inf P / integral_0^inf P with theta_CLM = alpha sigma*/sigma,
// P a fitted Eq. 3 (a cancels); fits alpha (the paper: 1.85, independent of phi).
struct FrictionalFractionOptions {
  ForceDistributionParameters distribution;
  double sigma_star = 1.0;
};
struct FrictionalFractionFit {
  FittedValue alpha;
  FitQuality quality;
};
FrictionalFractionFit fit_frictional_fraction(std::span<const double> sigma, std::span<const double> f,
                                              std::span<const double> f_error, const FrictionalFractionOptions& options);

}  // namespace thicket::analysis
