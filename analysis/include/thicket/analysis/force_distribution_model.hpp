#pragma once

namespace thicket::analysis {

// Eq. 3 of the paper (the empirical form of Mueth et al. 1998 and Blair et al. 2001) for the
// distribution of normalised normal forces theta = F_n / <F_n>:
//   P(theta) = a (1 - b exp(-c theta^2)) exp(-beta theta).
// Table 1: a = 1.12, b = 0.54, c = 33, beta = 1.0 at mu = 1e-4; b = 0 (pure exponential) as mu -> inf.
struct ForceDistributionParameters {
  double a = 1.0;
  double b = 0.0;
  double c = 1.0;
  double beta = 1.0;
};

// Throws std::invalid_argument unless beta > 0, c > 0 (when b != 0) and P >= 0 for all theta >= 0
// (b <= 1): what the integrals of Eq. 4 need to exist and to be a fraction.
void check_integrable(const ForceDistributionParameters& p);

double force_density(const ForceDistributionParameters& p, double theta);

// integral_t^inf P(theta) dtheta in closed form, for t >= 0:
//   a [ exp(-beta t)/beta - b/2 sqrt(pi/c) exp(-c t^2 - beta t) erfcx(sqrt(c) t + beta / (2 sqrt(c))) ]
// (complete the square in the exponent; erfcx(z) = exp(z^2) erfc(z) keeps it finite for small c).
double force_tail_integral(const ForceDistributionParameters& p, double t);

// Eq. 4: the fraction of contacts with theta >= theta_clm, integral_{theta_clm}^inf P over
// integral_0^inf P (independent of a).
double frictional_fraction(const ForceDistributionParameters& p, double theta_clm);

}  // namespace thicket::analysis
