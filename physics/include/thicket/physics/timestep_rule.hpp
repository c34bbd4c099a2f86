#pragma once
#include <optional>
#include <string>
#include <vector>

namespace thicket::physics {

// A time scale of the model and the fractions of it the time step may take.
struct Timescale {
  std::string key;             // e.g. "contact_time" (for reports)
  std::string name;            // e.g. "contact time t_c = pi sqrt(m_eff/k_n)"
  double value = 0.0;
  double auto_fraction = 0.0;  // `auto` uses value * auto_fraction (times the safety factor)
  // A fixed step above value * stable_fraction is refused unless allow_unstable (0: no limit).
  double stable_fraction = 0.0;
};

// One sphere size present in the scene, for the pair time scales.
struct SphereSpecies {
  double radius = 0.0;
  double mass = 0.0;
};

// The lubrication term's inputs to the viscous time tau_v.
struct LubricationTimescaleInputs {
  double viscosity = 0.0;  // eta_f
  double gap_min = 0.0;    // h_min / abar
  bool log_squeeze = false;  // model `full`: the normal resistance at h_min includes X
  // The squeeze is solved for (forces.lubrication.squeeze: implicit): tau_v no longer limits
  // the step; `full`'s explicit shear and rotation resistances do.
  bool implicit_squeeze = false;
};

// What sets the time scales: the smallest sphere, the stiffest and most damped interactions.
struct TimescaleInputs {
  double smallest_mass = 0.0;      // m_s = rho (4/3) pi a_s^3
  double smallest_diameter = 0.0;  // d_s
  std::optional<double> contact_stiffness;  // k_n, when the contact term is on
  double contact_damping = 0.0;             // gamma_n
  double contact_damping_ratio = 0.0;       // zeta of a per-pair dashpot 2 zeta sqrt(m_eff k_n)
  double contact_damping_per_mass = 0.0;    // g of a per-pair dashpot g m_eff (1/time)
  std::optional<double> drag_viscosity;     // eta_f, when drag is on
  std::optional<LubricationTimescaleInputs> lubrication;  // when lubrication is on
  std::vector<SphereSpecies> species;       // every size present (needed with lubrication)
  double shear_rate = 0.0;
  // The scales of other terms (plugins), each taken as it is.
  std::vector<Timescale> term_scales;
};

// tau_v = m_eff / (normal lubrication resistance at h_min) for the pair of species (a_i, a_j):
// m_eff = m_i m_j/(m_i + m_j), resistance 6 pi eta (a_i a_j/(a_i + a_j))^2 / h_min (+ X for `full`).
[[nodiscard]] double viscous_time(const SphereSpecies& first, const SphereSpecies& second,
                                  const LubricationTimescaleInputs& lubrication);
// The time of the lubrication that stays explicit when the squeeze is implicit: for `full`,
// min(m_eff/Y^A, I_i/Y^C_11, I_j/Y^C_11') at h_min (I = (2/5) m a^2); infinite for `normal`.
[[nodiscard]] double explicit_lubrication_time(const SphereSpecies& first, const SphereSpecies& second,
                                               const LubricationTimescaleInputs& lubrication);

// docs/physics.md, "Time step" (m_eff = m_s/2, two small spheres):
//   contact time t_c = pi sqrt(m_eff/k_n):            auto t_c/50,    limit t_c/10
//   dashpot time m_eff/gamma_n (if gamma_n > 0):       auto 0.1 of it, limit 2x (critical damping)
//     (with a damping ratio zeta, gamma_n = 2 zeta sqrt(m_eff k_n): m_eff/gamma_n = sqrt(m_eff/k_n)/(2 zeta);
//     with a damping per unit mass g, gamma_n = g m_eff: m_eff/gamma_n = 1/g for every pair)
//   drag time tau_drag = m_s/(3 pi eta_f d_s):         auto 0.1 of it, limit 2x
//   viscous time tau_v (with lubrication), the smallest viscous_time over the species pairs,
//     with a contact dashpot m_eff/(resistance at h_min + gamma_n of the pair), the two acting
//     together on a pair in overlap:                   auto 0.1 of it, limit 0.5x (at dt = tau_v
//     the speed-accuracy study's dense runs were stable but eta_s, Z and P(theta) were off by
//     20-90%; at 0.5 tau_v they agreed with 0.1 tau_v: docs/speed-accuracy.md)
//   the scales other terms give (term_scales), as they give them
// With none of these (no forces) the flow time 1/gdot (or 1) with auto 1e-3 and no limit.
[[nodiscard]] std::vector<Timescale> model_timescales(const TimescaleInputs& inputs);

// How damped a contact between two spheres of the smallest size is while they overlap
// (docs/physics.md, "Normal force", "Why it matters"): the pair's relative motion is the
// oscillator m_eff x'' + gamma x' + k_n x = 0 with gamma = S(h_min) (the lubrication's normal
// resistance at h_min, if lubrication is on) + gamma_n (the contact dashpot, if any) + m_eff/tau_drag
// (Stokes drag slows each sphere at 1/tau_drag, and so their relative motion), so
// zeta = gamma/(2 sqrt(m_eff k_n)) and the restitution is exp(-pi zeta/sqrt(1 - zeta^2)), 0 from
// zeta = 1. S(h_min) is fixed while k_n grows, so zeta falls as 1/sqrt(St k_n): stiff contacts
// bounce. Empty without a contact term.
struct OverlapDamping {
  double damping_ratio = 0.0;  // zeta
  double restitution = 0.0;    // e of a head-on collision at that zeta
};
[[nodiscard]] std::optional<OverlapDamping> overlap_damping(const TimescaleInputs& inputs);

struct TimestepChoice {
  double timestep = 0.0;
  bool automatic = false;
  std::string limiting_scale;  // the time scale that set (auto) or bounds (fixed) the step
  double limiting_value = 0.0;
  double limiting_fraction = 0.0;      // the auto_fraction of that scale
  std::optional<double> stable_limit;  // the largest fixed step accepted without allow_unstable
  std::string stable_limit_scale;
};

// `fixed` empty: auto = safety * min(value * auto_fraction).
[[nodiscard]] TimestepChoice choose_timestep(const std::vector<Timescale>& scales, std::optional<double> fixed,
                                             double safety);

}  // namespace thicket::physics
