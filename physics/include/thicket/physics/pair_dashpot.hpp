#pragma once

#include <cmath>

namespace thicket::physics {

// The inertia of a pair's relative motion, m_eff = m_i m_j/(m_i + m_j).
[[nodiscard]] inline double reduced_mass(double m_i, double m_j) noexcept { return m_i * m_j / (m_i + m_j); }

// The normal dashpot of a pair (docs/physics.md, "Normal force"), given one of three ways (at
// most one nonzero): the fixed coefficient gamma_n (`damping`); a damping ratio zeta of the pair's
// own spring-dashpot oscillator, 2 zeta sqrt(m_eff k_n), so that every pair rebounds with the
// same restitution whatever its masses and k_n; or a rate g per unit reduced mass, g m_eff (LAMMPS
// gran/hooke's gamma_n), the same damping rate for every pair, so that zeta = g sqrt(m_eff/k_n)/2
// and the restitution differ between pairs of other masses and change with k_n. The contact force
// and the step rule both take a pair's dashpot from here.
[[nodiscard]] inline double pair_dashpot(double damping, double damping_ratio, double damping_per_mass,
                                         double stiffness, double m_eff) noexcept {
  if (damping_ratio > 0.0) return 2.0 * damping_ratio * std::sqrt(m_eff * stiffness);
  if (damping_per_mass > 0.0) return damping_per_mass * m_eff;
  return damping;
}

}  // namespace thicket::physics
