#include "thicket/physics/timestep_rule.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "thicket/physics/lubrication_resistance.hpp"
#include "thicket/physics/pair_dashpot.hpp"

namespace thicket::physics {

double viscous_time(const SphereSpecies& first, const SphereSpecies& second,
                    const LubricationTimescaleInputs& lubrication) {
  const double gap_min = lubrication.gap_min * 0.5 * (first.radius + second.radius);
  const LubricationModel model = lubrication.log_squeeze ? LubricationModel::full : LubricationModel::normal;
  return reduced_mass(first.mass, second.mass) /
         lubrication_resistance(model, lubrication.viscosity, first.radius, second.radius, gap_min).normal();
}

namespace {
// tau_drag = m_s/(3 pi eta_f d_s): the time in which Stokes drag slows the smallest sphere.
double drag_time(const TimescaleInputs& inputs) {
  return inputs.smallest_mass / (3.0 * std::numbers::pi * *inputs.drag_viscosity * inputs.smallest_diameter);
}
}  // namespace

std::vector<Timescale> model_timescales(const TimescaleInputs& inputs) {
  std::vector<Timescale> scales;
  const double m_eff = 0.5 * inputs.smallest_mass;
  if (inputs.contact_stiffness) {
    scales.push_back({"contact_time", "contact time t_c = pi sqrt(m_eff/k_n)",
                      std::numbers::pi * std::sqrt(m_eff / *inputs.contact_stiffness), 1.0 / 50.0, 1.0 / 10.0});
    const double gamma = pair_dashpot(inputs.contact_damping, inputs.contact_damping_ratio,
                                      inputs.contact_damping_per_mass, *inputs.contact_stiffness, m_eff);
    if (gamma > 0.0) {
      scales.push_back({"dashpot_time",
                        inputs.contact_damping_ratio > 0.0      ? "dashpot time m_eff/gamma_n = sqrt(m_eff/k_n)/(2 zeta)"
                        : inputs.contact_damping_per_mass > 0.0 ? "dashpot time m_eff/gamma_n = 1/damping_per_mass"
                                                                : "dashpot time m_eff/gamma_n",
                        m_eff / gamma, 0.1, 2.0});
    }
  }
  if (inputs.drag_viscosity) {
    scales.push_back({"drag_time", "drag time m/(3 pi eta_f d)", drag_time(inputs), 0.1, 2.0});
  }
  if (inputs.lubrication) {
    if (inputs.species.empty()) throw std::invalid_argument("model_timescales: lubrication needs the species");
    std::optional<double> shortest;
    std::string pair_name;
    // A pair in overlap feels the lubrication at h_min and the contact dashpot at once: the two
    // damping rates add, and the step must resolve their sum. Taking each on its own let the
    // step reach 0.5/(rate) of both, about one velocity e-folding per step together, where a
    // critically damped dense suspension at k_n ~ 1e6 chattered (<theta^2> 58 against 1.6,
    // Z 4.2 against 5.3; docs/speed-accuracy.md, "The hard-sphere limit").
    const bool dashpot = inputs.contact_stiffness && (inputs.contact_damping > 0.0 || inputs.contact_damping_ratio > 0.0 ||
                                                      inputs.contact_damping_per_mass > 0.0);
    for (std::size_t k = 0; k < inputs.species.size(); ++k) {
      for (std::size_t l = k; l < inputs.species.size(); ++l) {
        double tau = viscous_time(inputs.species[k], inputs.species[l], *inputs.lubrication);
        if (dashpot) {
          const double pair_mass = reduced_mass(inputs.species[k].mass, inputs.species[l].mass);
          const double gamma = pair_dashpot(inputs.contact_damping, inputs.contact_damping_ratio,
                                            inputs.contact_damping_per_mass, *inputs.contact_stiffness, pair_mass);
          tau = 1.0 / (1.0 / tau + gamma / pair_mass);
        }
        if (!shortest || tau < *shortest) {
          shortest = tau;
          std::ostringstream pair;
          pair << "d = " << 2.0 * inputs.species[k].radius << " with d = " << 2.0 * inputs.species[l].radius;
          pair_name = pair.str();
        }
      }
    }
    scales.push_back({"lubrication_time",
                      std::string("viscous time tau_v = m_eff/(") +
                          (inputs.lubrication->log_squeeze ? "squeeze + log squeeze" : "squeeze") +
                          " resistance at h_min" + (dashpot ? " + contact dashpot gamma_n" : "") + ") of the pair " +
                          pair_name,
                      *shortest, 0.1, 0.5});
  }
  scales.insert(scales.end(), inputs.term_scales.begin(), inputs.term_scales.end());
  if (scales.empty()) {
    const double flow_time = inputs.shear_rate > 0.0 ? 1.0 / inputs.shear_rate : 1.0;
    scales.push_back({inputs.shear_rate > 0.0 ? "flow_time" : "unit_time", inputs.shear_rate > 0.0 ? "flow time 1/gdot" : "unit time (no forces, no flow)", flow_time,
                      1e-3, 0.0});
  }
  return scales;
}

std::optional<OverlapDamping> overlap_damping(const TimescaleInputs& inputs) {
  if (!inputs.contact_stiffness) return std::nullopt;
  const double m_eff = 0.5 * inputs.smallest_mass;
  double gamma = pair_dashpot(inputs.contact_damping, inputs.contact_damping_ratio, inputs.contact_damping_per_mass,
                              *inputs.contact_stiffness, m_eff);
  if (inputs.drag_viscosity) gamma += m_eff / drag_time(inputs);
  if (inputs.lubrication) {
    const SphereSpecies smallest{0.5 * inputs.smallest_diameter, inputs.smallest_mass};
    gamma += m_eff / viscous_time(smallest, smallest, *inputs.lubrication);
  }
  OverlapDamping damping;
  damping.damping_ratio = gamma / (2.0 * std::sqrt(m_eff * *inputs.contact_stiffness));
  const double zeta = damping.damping_ratio;
  damping.restitution = zeta < 1.0 ? std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta)) : 0.0;
  return damping;
}

TimestepChoice choose_timestep(const std::vector<Timescale>& scales, std::optional<double> fixed, double safety) {
  if (scales.empty()) throw std::invalid_argument("choose_timestep: no time scale");
  if (!(safety > 0.0)) throw std::invalid_argument("choose_timestep: safety must be positive");
  TimestepChoice choice;
  double best_auto = std::numeric_limits<double>::infinity();
  for (const Timescale& scale : scales) {
    const double candidate = scale.value * scale.auto_fraction;
    if (candidate < best_auto) {
      best_auto = candidate;
      choice.limiting_scale = scale.name;
      choice.limiting_value = scale.value;
      choice.limiting_fraction = scale.auto_fraction;
    }
    if (scale.stable_fraction > 0.0) {
      const double limit = scale.value * scale.stable_fraction;
      if (!choice.stable_limit || limit < *choice.stable_limit) {
        choice.stable_limit = limit;
        choice.stable_limit_scale = scale.name;
      }
    }
  }
  choice.automatic = !fixed.has_value();
  choice.timestep = fixed ? *fixed : safety * best_auto;
  return choice;
}

}  // namespace thicket::physics
