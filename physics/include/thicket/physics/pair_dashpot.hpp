#pragma once

#include <cmath>

namespace thicket::physics {

// The inertia of a pair's relative motion, m_eff = m_i m_j/(m_i + m_j).
[[nodiscard]] inline double reduced_mass(double m_i, double m_j) noexcept { return m_i * m_j / (m_i + m_j); }

// The normal dashpot of a pair (docs/physics.md, "Normal force"): the fixed coefficient gamma_n,
// or, given a damping ratio zeta of the pair's own spring-dashpot oscillator, 2 zeta sqrt(m_eff k_n),
// so that every pair rebounds with the same restitution whatever its masses. The contact force
// and the step rule both take a pair's dashpot from here.
[[nodiscard]] inline double pair_dashpot(double damping, double damping_ratio, double stiffness, double m_eff) noexcept {
  return damping_ratio > 0.0 ? 2.0 * damping_ratio * std::sqrt(m_eff * stiffness) : damping;
}

}  // namespace thicket::physics
