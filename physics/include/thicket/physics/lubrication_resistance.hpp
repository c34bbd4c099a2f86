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

// The parts of a pair's resistances that depend on the spheres alone (radii, eta), not on the
// gap: the resistances are these times 1/h_eff (the squeeze) or L = ln(abar/h_eff) (the
// others). A force loop computes them once per pair of sizes (LubricationForce), and
// resistance_at() gives bitwise what lubrication_resistance() gives: each resistance is the
// same expression, evaluated left to right, whose last operation is the / h_eff or the * L.
struct LubricationCoefficients {
  double squeeze = 0.0;      // 6 pi eta (a_i a_j/(a_i + a_j))^2
  double mean_radius = 0.0;  // abar = (a_i + a_j)/2, as 0.5 (a_i + a_j)
  bool full = false;         // the model keeps the ln(1/xi) terms
  double log_squeeze = 0.0;  // X / L, and so on
  double shear = 0.0;
  double pump_i = 0.0;
  double pump_j = 0.0;
  double rotation_i = 0.0;
  double rotation_j = 0.0;
  double rotation_ij = 0.0;
};

[[nodiscard]] inline LubricationCoefficients lubrication_coefficients(LubricationModel model, double viscosity,
                                                                      double a_i, double a_j) {
  constexpr double pi = std::numbers::pi;
  LubricationCoefficients c;
  const double reduced_radius = a_i * a_j / (a_i + a_j);
  c.squeeze = 6.0 * pi * viscosity * reduced_radius * reduced_radius;
  c.mean_radius = 0.5 * (a_i + a_j);
  if (model == LubricationModel::normal) return c;
  c.full = true;
  const double beta = a_j / a_i;
  const double one_beta = 1.0 + beta;
  const double one_beta_cubed = one_beta * one_beta * one_beta;
  // Y^B_11 and Y^C_11 of a sphere of radius a facing one of radius b (b_ratio = b/a): the torque
  // on j is the torque on i with i and j swapped, which is these with (a_j, 1/beta).
  const auto pump = [&](double a, double b_ratio) {
    return -4.0 * pi * viscosity * a * a * b_ratio * (4.0 + b_ratio) / (5.0 * (1.0 + b_ratio) * (1.0 + b_ratio));
  };
  const auto rotation = [&](double a, double b_ratio) {
    return 8.0 * pi * viscosity * a * a * a * 2.0 * b_ratio / (5.0 * (1.0 + b_ratio));
  };
  c.log_squeeze = 6.0 * pi * viscosity * a_i * beta * (1.0 + 7.0 * beta + beta * beta) / (5.0 * one_beta_cubed);
  c.shear = 6.0 * pi * viscosity * a_i * 4.0 * beta * (2.0 + beta + 2.0 * beta * beta) / (15.0 * one_beta_cubed);
  c.pump_i = pump(a_i, beta);
  c.pump_j = pump(a_j, 1.0 / beta);
  c.rotation_i = rotation(a_i, beta);
  c.rotation_j = rotation(a_j, 1.0 / beta);
  c.rotation_ij = 8.0 * pi * viscosity * a_i * a_i * a_i * beta * beta / (10.0 * one_beta);
  return c;
}

// The resistances of the pair at the regularised gap h_eff > 0.
[[nodiscard]] inline LubricationResistance resistance_at(const LubricationCoefficients& c, double effective_gap) {
  LubricationResistance r;
  r.squeeze = c.squeeze / effective_gap;
  if (!c.full) return r;
  const double log_term = std::log(c.mean_radius / effective_gap);
  r.log_squeeze = c.log_squeeze * log_term;
  r.shear = c.shear * log_term;
  r.pump_i = c.pump_i * log_term;
  r.pump_j = c.pump_j * log_term;
  r.rotation_i = c.rotation_i * log_term;
  r.rotation_j = c.rotation_j * log_term;
  r.rotation_ij = c.rotation_ij * log_term;
  return r;
}

// 6 pi eta (a_i a_j/(a_i + a_j))^2 / h_eff: (3/2) pi eta a^2 / h_eff for equal spheres.
[[nodiscard]] inline double squeeze_resistance(double viscosity, double a_i, double a_j, double effective_gap) {
  return lubrication_coefficients(LubricationModel::normal, viscosity, a_i, a_j).squeeze / effective_gap;
}

// The resistances the model keeps (the others stay 0), at the regularised gap h_eff > 0.
[[nodiscard]] inline LubricationResistance lubrication_resistance(LubricationModel model, double viscosity,
                                                                  double a_i, double a_j, double effective_gap) {
  return resistance_at(lubrication_coefficients(model, viscosity, a_i, a_j), effective_gap);
}

}  // namespace thicket::physics
