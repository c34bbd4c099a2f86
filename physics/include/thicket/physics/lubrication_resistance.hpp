#pragma once
#include <cmath>
#include <numbers>

namespace thicket::physics {

// Which Jeffrey-Onishi terms the lubrication force keeps (docs/physics.md, "Lubrication").
enum class LubricationModel {
  normal,  // the 1/h squeeze only
  full,    // squeeze + the ln(1/xi) squeeze, shear, pump and rotation terms, with torques
};

// The scalar resistances of one pair of spheres (radii a_i, a_j) at the regularised gap h_eff:
// the leading singular terms of Jeffrey & Onishi (1984), J. Fluid Mech. 139, 261, in the
// dimensional form of Ball & Melrose (1997), Adv. Colloid Interface Sci. 59, 19, and Ness & Sun
// (2015), PRE 91, 012201, exactly as the spec writes them (beta = a_j/a_i, abar = (a_i + a_j)/2,
// L = ln(abar/h_eff) = ln(1/xi) with JO's xi = h/abar).
struct LubricationResistance {
  double squeeze = 0.0;      // 6 pi eta (a_i a_j/(a_i + a_j))^2 / h_eff
  double log_squeeze = 0.0;  // X    = 6 pi eta a_i beta (1 + 7 beta + beta^2)/(5 (1 + beta)^3) L
  double shear = 0.0;        // Y^A  = 6 pi eta a_i 4 beta (2 + beta + 2 beta^2)/(15 (1 + beta)^3) L
  double pump_i = 0.0;       // Y^B_11 = -4 pi eta a_i^2 beta (4 + beta)/(5 (1 + beta)^2) L
  double pump_j = 0.0;       // Y^B_21: Y^B_11 with a_i -> a_j, beta -> 1/beta
  double rotation_i = 0.0;   // Y^C_11 = 8 pi eta a_i^3 2 beta/(5 (1 + beta)) L
  double rotation_j = 0.0;   // Y^C_11 seen from j (a_i -> a_j, beta -> 1/beta): the torque on j
  double rotation_ij = 0.0;  // Y^C_12 = 8 pi eta a_i^3 beta^2/(10 (1 + beta)) L, symmetric in i <-> j

  // The coefficient of -(v_ij . n) n in the force on i.
  [[nodiscard]] double normal() const { return squeeze + log_squeeze; }
};

// 6 pi eta (a_i a_j/(a_i + a_j))^2 / h_eff: (3/2) pi eta a^2 / h_eff for equal spheres.
[[nodiscard]] inline double squeeze_resistance(double viscosity, double a_i, double a_j, double effective_gap) {
  const double reduced_radius = a_i * a_j / (a_i + a_j);
  return 6.0 * std::numbers::pi * viscosity * reduced_radius * reduced_radius / effective_gap;
}

// The resistances the model keeps (the others stay 0), at the regularised gap h_eff > 0.
[[nodiscard]] inline LubricationResistance lubrication_resistance(LubricationModel model, double viscosity,
                                                                  double a_i, double a_j, double effective_gap) {
  constexpr double pi = std::numbers::pi;
  LubricationResistance r;
  r.squeeze = squeeze_resistance(viscosity, a_i, a_j, effective_gap);
  if (model == LubricationModel::normal) return r;

  const double log_term = std::log(0.5 * (a_i + a_j) / effective_gap);
  const double beta = a_j / a_i;
  const double one_beta = 1.0 + beta;
  const double one_beta_cubed = one_beta * one_beta * one_beta;
  // Y^B_11 and Y^C_11 of a sphere of radius a facing one of radius b (b_ratio = b/a): the torque
  // on j is the torque on i with i and j swapped, which is these with (a_j, 1/beta).
  const auto pump = [&](double a, double b_ratio) {
    return -4.0 * pi * viscosity * a * a * b_ratio * (4.0 + b_ratio) / (5.0 * (1.0 + b_ratio) * (1.0 + b_ratio)) *
           log_term;
  };
  const auto rotation = [&](double a, double b_ratio) {
    return 8.0 * pi * viscosity * a * a * a * 2.0 * b_ratio / (5.0 * (1.0 + b_ratio)) * log_term;
  };
  r.log_squeeze = 6.0 * pi * viscosity * a_i * beta * (1.0 + 7.0 * beta + beta * beta) / (5.0 * one_beta_cubed) *
                  log_term;
  r.shear = 6.0 * pi * viscosity * a_i * 4.0 * beta * (2.0 + beta + 2.0 * beta * beta) / (15.0 * one_beta_cubed) *
            log_term;
  r.pump_i = pump(a_i, beta);
  r.pump_j = pump(a_j, 1.0 / beta);
  r.rotation_i = rotation(a_i, beta);
  r.rotation_j = rotation(a_j, 1.0 / beta);
  r.rotation_ij = 8.0 * pi * viscosity * a_i * a_i * a_i * beta * beta / (10.0 * one_beta) * log_term;
  return r;
}

}  // namespace thicket::physics
