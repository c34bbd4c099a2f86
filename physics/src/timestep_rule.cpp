#include "thicket/physics/timestep_rule.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace thicket::physics {

std::vector<Timescale> model_timescales(const TimescaleInputs& inputs) {
  std::vector<Timescale> scales;
  const double m_eff = 0.5 * inputs.smallest_mass;
  if (inputs.contact_stiffness) {
    scales.push_back({"contact_time", "contact time t_c = pi sqrt(m_eff/k_n)",
                      std::numbers::pi * std::sqrt(m_eff / *inputs.contact_stiffness), 1.0 / 50.0, 1.0 / 10.0});
    if (inputs.contact_damping > 0.0) {
      scales.push_back({"dashpot_time", "dashpot time m_eff/gamma_n", m_eff / inputs.contact_damping, 0.1, 2.0});
    }
  }
  if (inputs.drag_viscosity) {
    scales.push_back({"drag_time", "drag time m/(3 pi eta_f d)",
                      inputs.smallest_mass / (3.0 * std::numbers::pi * *inputs.drag_viscosity * inputs.smallest_diameter),
                      0.1, 2.0});
  }
  if (scales.empty()) {
    const double flow_time = inputs.shear_rate > 0.0 ? 1.0 / inputs.shear_rate : 1.0;
    scales.push_back({inputs.shear_rate > 0.0 ? "flow_time" : "unit_time", inputs.shear_rate > 0.0 ? "flow time 1/gdot" : "unit time (no forces, no flow)", flow_time,
                      1e-3, 0.0});
  }
  return scales;
}

TimestepChoice choose_timestep(const std::vector<Timescale>& scales, std::optional<double> fixed, double safety) {
  if (scales.empty()) throw std::invalid_argument("choose_timestep: no time scale");
  if (!(safety > 0.0 && safety <= 1.0)) throw std::invalid_argument("choose_timestep: safety must be in (0, 1]");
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
