#include "thicket/physics/builtin_force_terms.hpp"

#include <algorithm>
#include <limits>
#include <memory>
#include <string>

#include "thicket/framework/config_error.hpp"
#include "thicket/physics/force_term_registry.hpp"
#include "thicket/physics/stokes_drag.hpp"

namespace thicket::physics {

ParameterBinding<AutoStiffnessParameters> auto_stiffness_binding() {
  using P = AutoStiffnessParameters;
  ParameterBinding<P> rule(
      "auto_stiffness",
      "k_n from the flow: over windows of strain, k_n <- k_n measured/target (exact for hard spheres, whose "
      "overlaps scale as F/k_n), until the observers' warm-up ends; then held");
  rule.real(&P::target_overlap, "overlap", "the target of the overlap statistic, as a fraction of d_s")
      .is_required()
      .greater_than(0.0)
      .less_than(0.1);
  rule.choice(&P::statistic, "statistic",
              "mean: the mean overlap of the contacts; max: the largest overlap of a step (both averaged over "
              "the window's steps)",
              {{"mean", OverlapStatistic::mean}, {"max", OverlapStatistic::max}});
  rule.real(&P::initial_stiffness, "initial", "k_n to start from (force per overlap)").greater_than(0.0);
  rule.optional_real(&P::until, "until",
                     "strain after which k_n is held (default: the earliest warm-up, after.strain, of the "
                     "observers; every observer must start at or after it)")
      .at_least(0.0);
  rule.real(&P::window_strain, "window", "strain over which each measurement is averaged").greater_than(0.0);
  rule.real(&P::tolerance, "tolerance", "no change while the measurement is within this fraction of the target")
      .at_least(0.0)
      .less_than(1.0);
  rule.real(&P::smallest_stiffness, "smallest", "lower bound of k_n").greater_than(0.0);
  rule.real(&P::largest_stiffness, "largest", "upper bound of k_n").greater_than(0.0);
  rule.choice(&P::stop_off_target, "off_target",
              "what the run does when the warm-up ends with the overlap off its target because k_n is held at a "
              "bound or the state is jammed: continue (average it all the same; the summary says so) or stop "
              "(status `stopped: ...`, the state kept in /final/, exit code 3; a sweep keeps it as done)",
              {{"continue", false}, {"stop", true}});
  return rule;
}

ParameterBinding<ContactTermParameters> contact_binding() {
  using P = ContactTermParameters;
  ParameterBinding<P> contact(
      "contact", "Hookean normal contact with Coulomb friction through a tangential spring with history");
  contact.real_or_auto(&P::stiffness, &P::stiffness_is_auto, "stiffness",
                       "normal spring k_n (force per overlap); auto: set from the flow during the warm-up by "
                       "auto_stiffness, then held")
      .greater_than(0.0);
  contact.section(&P::auto_stiffness, auto_stiffness_binding(), "auto_stiffness",
                  "with stiffness: auto, the rule that sets k_n so that an overlap statistic meets a target "
                  "(docs/physics.md, \"Stiffness that follows the stress\")");
  contact.real(&P::damping, "damping", "normal dashpot gamma_n (force per normal speed)").at_least(0.0);
  contact.optional_real(&P::restitution, "restitution",
                        "instead of damping: the normal restitution e of each pair's spring-dashpot, "
                        "gamma_n = 2 zeta sqrt(m_eff k_n) with zeta = -ln e/sqrt(pi^2 + ln^2 e) "
                        "(e = 0: critical damping), following k_n")
      .at_least(0.0)
      .less_than(1.0);
  contact.real_if_given(&P::damping_per_mass, "damping_per_mass",
                        "instead of damping: the normal dashpot per unit reduced mass, LAMMPS gran/hooke's "
                        "gamma_n (units 1/time): each pair's gamma_n is this times its m_eff = "
                        "m_i m_j/(m_i + m_j), so zeta = damping_per_mass sqrt(m_eff/k_n)/2")
      .at_least(0.0);
  // Above 2/7 the tangential oscillation outpaces the normal one by sqrt(7 ratio / 2), which
  // the time-step rule does not see; at 1 it is 1.9 times faster, still well inside t_c/50.
  contact.real(&P::tangential_ratio, "tangential_ratio",
               "k_t / k_n of the tangential spring (2/7: the tangential and normal oscillations of two spheres "
               "have the same period)")
      .greater_than(0.0)
      .at_most(1.0);
  contact.real(&P::friction, "friction",
               "Coulomb friction coefficient mu, |F_t| <= mu |F_n|; 0: frictionless, no contact history kept")
      .at_least(0.0);
  contact.real(&P::critical_load, "critical_load",
               "critical load model: friction acts only while |F_n| > F_CLM (force units); 0: always")
      .at_least(0.0);
  contact.choice(&P::cap, "cap",
                 "Coulomb bound with the critical load: full = mu |F_n| (the paper), reduced = mu (|F_n| - F_CLM)",
                 {{"full", FrictionCap::full}, {"reduced", FrictionCap::reduced}});
  return contact;
}

ParameterBinding<LubricationParameters> lubrication_binding() {
  using P = LubricationParameters;
  ParameterBinding<P> lubrication(
      "lubrication", "pairwise lubrication, the leading singular Jeffrey-Onishi terms, for gaps h < gap_max abar");
  lubrication.choice(&P::model, "model",
                     "normal: the 1/h squeeze only; full: adds the ln(abar/h) squeeze, shear, pump and rotation "
                     "terms and their torques",
                     {{"normal", LubricationModel::normal}, {"full", LubricationModel::full}});
  lubrication.choice(&P::squeeze, "squeeze",
                     "explicit: the normal resistance at the half-step velocities (the step stays below tau_v/2); "
                     "implicit: solved for at the next half-step velocities (conjugate gradients), no limit from "
                     "tau_v",
                     {{"explicit", SqueezeStep::explicit_}, {"implicit", SqueezeStep::implicit}});
  lubrication.real(&P::squeeze_tolerance, "squeeze_tolerance",
                   "implicit squeeze: the solve stops at |residual| <= squeeze_tolerance |impulse of the step|")
      .greater_than(0.0)
      .less_than(1.0);
  lubrication.real(&P::gap_min, "gap_min",
                   "regularisation h_min / abar: a smaller gap (or an overlap) uses h_min (abar = the pair's mean "
                   "radius); must be below gap_max")
      .greater_than(0.0)
      .less_than(1.0);
  lubrication.real(&P::gap_max, "gap_max",
                   "cut-off h_max / abar: no force at or beyond h_max (at most 1, where ln(abar/h) turns negative)")
      .greater_than(0.0)
      .at_most(1.0);
  return lubrication;
}

double auto_stiffness_until(const Settings& rule, std::optional<double> observers_warm_up) {
  if (rule.has("until")) return rule.real("until");
  // Without observers nothing averages: k_n may follow the flow for the whole run.
  if (!observers_warm_up) return std::numeric_limits<double>::infinity();
  if (!(*observers_warm_up > 0.0)) {
    rule.fail("until",
              "a strain until which k_n adapts, or observers that all start after a warm-up "
              "(after: {strain: w > 0}), which then sets it",
              "an observer without a warm-up");
  }
  return *observers_warm_up;
}

namespace {

std::unique_ptr<ForceTerm> make_contact(const Settings& settings, ForceTermSetup& setup) {
  const ContactTermParameters parameters = contact_binding().read(settings);
  ContactParameters law = parameters;
  if (parameters.stiffness_is_auto) {
    if (!parameters.auto_stiffness) {
      settings.fail("auto_stiffness", "with stiffness: auto, its rule auto_stiffness: {overlap: TARGET}", "none");
    }
    law.stiffness = parameters.auto_stiffness->initial_stiffness;
  }
  if (parameters.restitution) law.damping_ratio = damping_ratio_of_restitution(*parameters.restitution);
  auto term = std::make_unique<ContactForce>(law);
  if (parameters.stiffness_is_auto) {
    StiffnessRuleSettings rule = *parameters.auto_stiffness;
    rule.until_strain = auto_stiffness_until(settings.section("auto_stiffness"), setup.observers_warm_up);
    term->follow_rule(rule);
  }
  return term;
}

std::unique_ptr<ForceTerm> make_lubrication(const Settings& settings, ForceTermSetup& setup) {
  LubricationParameters parameters = lubrication_binding().read(settings);
  parameters.viscosity = setup.fluid_viscosity;
  if (!(parameters.gap_min < parameters.gap_max)) {
    settings.fail("gap_min", "gap_min < gap_max (" + number_text(parameters.gap_max) + ")",
                  number_text(parameters.gap_min));
  }
  const std::vector<double>& radius = setup.particles.radius;
  return std::make_unique<LubricationForce>(parameters, *std::max_element(radius.begin(), radius.end()));
}

}  // namespace

void register_builtin_force_terms(Registry& registry) {
  add_force_term(registry,
                 ComponentInfo{"contact",
                               "Hookean normal contact F = -k_n delta n, optional normal dashpot, and friction: "
                               "tangential spring F_t = -k_t s with history, Coulomb cap mu |F_n|, critical load model",
                               contact_binding().schema()},
                 make_contact);
  add_force_term(
      registry,
      ComponentInfo{"drag", "Stokes drag -3 pi eta_f d (v - u_inf) and torque -pi eta_f d^3 (omega - omega_inf)",
                    std::make_shared<const ParameterSchema>("drag", "Stokes drag relative to the imposed flow")},
      [](const Settings&, ForceTermSetup& setup) { return std::make_unique<StokesDrag>(setup.fluid_viscosity); });
  add_force_term(registry,
                 ComponentInfo{"lubrication",
                               "squeeze -6 pi eta_f (a_i a_j/(a_i + a_j))^2/h_eff (v_ij . n) n, h_eff = max(h, h_min), "
                               "for h < h_max; model full adds the log terms",
                               lubrication_binding().schema()},
                 make_lubrication);
}

}  // namespace thicket::physics
