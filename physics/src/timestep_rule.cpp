#include "thicket/physics/timestep_rule.hpp"

#include <algorithm>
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

double explicit_lubrication_time(const SphereSpecies& first, const SphereSpecies& second,
                                 const LubricationTimescaleInputs& lubrication) {
  const double gap_min = lubrication.gap_min * 0.5 * (first.radius + second.radius);
  const LubricationModel model = lubrication.log_squeeze ? LubricationModel::full : LubricationModel::normal;
  const LubricationResistance resistance =
      lubrication_resistance(model, lubrication.viscosity, first.radius, second.radius, gap_min);
  if (!(resistance.shear > 0.0)) return std::numeric_limits<double>::infinity();  // `normal`: none
  // A solid sphere's moment of inertia (2/5) m a^2.
  const double inertia_first = 0.4 * first.mass * first.radius * first.radius;
  const double inertia_second = 0.4 * second.mass * second.radius * second.radius;
  return std::min({reduced_mass(first.mass, second.mass) / resistance.shear, inertia_first / resistance.rotation_i,
                   inertia_second / resistance.rotation_j});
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
    const LubricationTimescaleInputs& lubrication = *inputs.lubrication;
    // A pair in overlap feels the lubrication at h_min and the contact dashpot at once: the two
    // damping rates add, and the step must resolve their sum. Taking each on its own let the
    // step reach 0.5/(rate) of both, about one velocity e-folding per step together, where a
    // critically damped dense suspension at k_n ~ 1e6 chattered (<theta^2> 58 against 1.6,
    // Z 4.2 against 5.3; docs/speed-accuracy.md, "The hard-sphere limit"). An implicit squeeze
    // leaves the dashpot its own scale (dashpot_time).
    const bool dashpot = !lubrication.implicit_squeeze && inputs.contact_stiffness &&
                         (inputs.contact_damping > 0.0 || inputs.contact_damping_ratio > 0.0 ||
                          inputs.contact_damping_per_mass > 0.0);
    // The shortest of a time over the pairs of species, and the pair's name.
    const auto shortest_over_pairs = [&](const auto& time_of) {
      std::pair<double, std::string> shortest{std::numeric_limits<double>::infinity(), ""};
      for (std::size_t k = 0; k < inputs.species.size(); ++k) {
        for (std::size_t l = k; l < inputs.species.size(); ++l) {
          const double tau = time_of(inputs.species[k], inputs.species[l]);
          if (!(tau < shortest.first)) continue;
          std::ostringstream pair;
          pair << "d = " << 2.0 * inputs.species[k].radius << " with d = " << 2.0 * inputs.species[l].radius;
          shortest = {tau, pair.str()};
        }
      }
      return shortest;
    };
    const auto [viscous, viscous_pair] = shortest_over_pairs([&](const SphereSpecies& a, const SphereSpecies& b) {
      const double tau = viscous_time(a, b, lubrication);
      if (!dashpot) return tau;
      const double pair_mass = reduced_mass(a.mass, b.mass);
      const double gamma = pair_dashpot(inputs.contact_damping, inputs.contact_damping_ratio,
                                        inputs.contact_damping_per_mass, *inputs.contact_stiffness, pair_mass);
      return 1.0 / (1.0 / tau + gamma / pair_mass);
    });
    const std::string viscous_name = std::string("viscous time tau_v = m_eff/(") +
                                     (lubrication.log_squeeze ? "squeeze + log squeeze" : "squeeze") +
                                     " resistance at h_min" + (dashpot ? " + contact dashpot gamma_n" : "") +
                                     ") of the pair " + viscous_pair;
    if (!lubrication.implicit_squeeze) {
      scales.push_back({"lubrication_time", viscous_name, viscous, 0.1, 0.5});
    } else {
      // Reported, not a limit: the squeeze is solved for at the step's end.
      scales.push_back({"lubrication_time", viscous_name + " (not a limit: the squeeze is implicit)", viscous,
                        std::numeric_limits<double>::infinity(), 0.0});
      // What `full` keeps explicit: its ln(abar/h) shear and rotation resistances, dampers too.
      if (lubrication.log_squeeze) {
        const auto [rest, rest_pair] = shortest_over_pairs([&](const SphereSpecies& a, const SphereSpecies& b) {
          return explicit_lubrication_time(a, b, lubrication);
        });
        scales.push_back({"lubrication_shear_time",
                          "shear and rotation time min(m_eff/Y^A, I/Y^C_11) at h_min of the pair " + rest_pair +
                              " (the squeeze is implicit)",
                          rest, 0.1, 0.5});
      }
    }
  }
  scales.insert(scales.end(), inputs.term_scales.begin(), inputs.term_scales.end());
  // Only scales that set no step (an implicit squeeze's tau_v): the flow's, as without forces.
  if (std::none_of(scales.begin(), scales.end(),
                   [](const Timescale& scale) { return std::isfinite(scale.auto_fraction); })) {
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
