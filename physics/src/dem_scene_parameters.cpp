// The DEM's scene keys and force terms, declared once.
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "thicket/physics/dem_scene.hpp"
#include "thicket/physics/compression_packer.hpp"
#include "thicket/physics/random_insertion_packer.hpp"

namespace thicket::physics {
namespace {

ParameterSpec declare(std::string name, ParameterType type, std::string doc, std::string default_value = "") {
  ParameterSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.doc = std::move(doc);
  spec.default_value = std::move(default_value);
  return spec;
}

ParameterSpec above(ParameterSpec spec, double min, bool inclusive) {
  spec.bounds.min = min;
  spec.bounds.min_inclusive = inclusive;
  return spec;
}

ParameterSpec below(ParameterSpec spec, double max, bool inclusive) {
  spec.bounds.max = max;
  spec.bounds.max_inclusive = inclusive;
  return spec;
}

ParameterSpec required(ParameterSpec spec) {
  spec.required = true;
  return spec;
}

ParameterSpec of(ParameterSpec spec, std::shared_ptr<const ParameterSchema> section) {
  spec.section = std::move(section);
  return spec;
}

ParameterSpec at_least(ParameterSpec spec, std::size_t items) {
  spec.min_items = items;
  return spec;
}

constexpr bool inclusive = true;
constexpr bool exclusive = false;

std::shared_ptr<const ParameterSchema> explicit_particle_schema() {
  auto item = std::make_shared<ParameterSchema>("explicit particle", "one sphere placed by hand");
  item->add(required(declare("position", ParameterType::vector3, "centre [x, y, z] inside the box (length units d_s)")));
  item->add(required(above(declare("diameter", ParameterType::real, "diameter (length units d_s)"), 0.0, exclusive)));
  item->add(declare("velocity", ParameterType::vector3, "initial lab-frame velocity", "[0, 0, 0]"));
  item->add(declare("angular_velocity", ParameterType::vector3, "initial angular velocity", "[0, 0, 0]"));
  return item;
}

std::shared_ptr<const ParameterSchema> particles_schema() {
  auto particles = std::make_shared<ParameterSchema>(
      "particles", "the spheres: a number to pack (count), a list (explicit), or a previous run's final state (from)");
  particles->add(below(above(declare("count", ParameterType::integer,
                                     "number of spheres to pack randomly in a cube sized by volume_fraction"),
                             1.0, inclusive),
                       max_particle_count, inclusive));
  particles->add(at_least(above(declare("diameters", ParameterType::real_list,
                                        "the species' diameters with count (length units: the smallest is d_s)",
                                        "[1, 1.4]"),
                                0.0, exclusive),
                          1));
  particles->add(at_least(above(declare("volume_ratio", ParameterType::real_list,
                                        "total volume of each species, relative, same length as diameters "
                                        "(default: equal volumes)"),
                                0.0, exclusive),
                          1));
  particles->add(at_least(of(declare("explicit", ParameterType::section_list,
                                     "spheres given one by one (needs a top-level box)"),
                             explicit_particle_schema()),
                          1));
  particles->add(declare("from", ParameterType::path,
                         "a previous run's output file (.h5): start from its /final/ state and box"));
  particles->add(above(declare("density", ParameterType::real,
                               "particle density rho (mass units eta_f d_s / gdot); or set flow.stokes_number", "1"),
                       0.0, exclusive));
  particles->exactly_one_of({"count", "explicit", "from"});
  return particles;
}

std::shared_ptr<const ParameterSchema> auto_stiffness_schema() {
  auto rule = std::make_shared<ParameterSchema>(
      "auto_stiffness",
      "k_n from the flow: over windows of strain, k_n <- k_n measured/target (exact for hard spheres, whose "
      "overlaps scale as F/k_n), until the observers' warm-up ends; then held");
  rule->add(required(below(above(declare("overlap", ParameterType::real,
                                         "the target of the overlap statistic, as a fraction of d_s"),
                                 0.0, exclusive),
                           0.1, exclusive)));
  ParameterSpec statistic = declare("statistic", ParameterType::choice,
                                    "mean: the mean overlap of the contacts; max: the largest overlap of a step "
                                    "(both averaged over the window's steps)",
                                    "mean");
  statistic.choices = {"mean", "max"};
  rule->add(std::move(statistic));
  rule->add(above(declare("initial", ParameterType::real, "k_n to start from (force per overlap)", "1e5"), 0.0,
                  exclusive));
  rule->add(above(declare("until", ParameterType::real,
                          "strain after which k_n is held (default: the earliest warm-up, after.strain, of the "
                          "observers; every observer must start at or after it)"),
                  0.0, inclusive));
  rule->add(above(declare("window", ParameterType::real, "strain over which each measurement is averaged", "0.1"),
                  0.0, exclusive));
  rule->add(below(above(declare("tolerance", ParameterType::real,
                                "no change while the measurement is within this fraction of the target", "0.25"),
                        0.0, inclusive),
                  1.0, exclusive));
  rule->add(above(declare("smallest", ParameterType::real, "lower bound of k_n", "100"), 0.0, exclusive));
  rule->add(above(declare("largest", ParameterType::real, "upper bound of k_n", "1e12"), 0.0, exclusive));
  return rule;
}

}  // namespace

std::vector<ParameterSpec> dem_scene_parameters() {
  std::vector<ParameterSpec> specs;
  specs.push_back(required(of(declare("particles", ParameterType::section, "the spheres"), particles_schema())));

  auto box = std::make_shared<ParameterSchema>("box", "the periodic Lees-Edwards box, for particles.explicit");
  box->add(required(above(declare("size", ParameterType::vector3, "[Lx, Ly, Lz]: flow, gradient, vorticity"), 0.0,
                          exclusive)));
  specs.push_back(of(declare("box", ParameterType::section, "the box, required with particles.explicit"), box));

  std::ostringstream phi_doc;
  phi_doc << "solid volume fraction phi of the packed cube, with particles.count: random insertion up to "
          << RandomInsertionPacker::reachable_volume_fraction << ", growth with FIRE relaxation up to "
          << CompressionPacker::reachable_volume_fraction;
  specs.push_back(
      below(above(declare("volume_fraction", ParameterType::real, phi_doc.str()), 0.0, exclusive), 0.74, exclusive));

  auto compression = std::make_shared<ParameterSchema>(
      "compression", "compression under shear: the box shrinks while the suspension flows, the volume fraction "
                     "rising linearly with strain to volume_fraction, then held");
  compression->add(below(above(declare("start", ParameterType::real,
                                       "with particles.count: the volume fraction packed at strain 0 (at most the "
                                       "packing's limit); with particles.from, that state's own"),
                               0.0, exclusive),
                         CompressionPacker::reachable_volume_fraction, inclusive));
  compression->add(required(above(declare("rate", ParameterType::real,
                                          "d phi / d strain: slow enough for the flow to stay steady "
                                          "(docs/physics.md, \"Reaching jamming\")"),
                                  0.0, exclusive)));
  specs.push_back(of(declare("compression", ParameterType::section,
                             "reach volume_fraction by compressing under shear (beyond the packing's limit)"),
                     compression));

  auto fluid = std::make_shared<ParameterSchema>("fluid", "the suspending fluid");
  fluid->add(above(declare("viscosity", ParameterType::real, "eta_f (the viscosity unit)", "1"), 0.0, exclusive));
  specs.push_back(of(declare("fluid", ParameterType::section, "the suspending fluid", "{}"), fluid));

  auto flow = std::make_shared<ParameterSchema>("flow", "the imposed simple shear u = gdot y x_hat");
  flow->add(above(declare("shear_rate", ParameterType::real, "gdot (the inverse time unit); 0: no flow", "1"), 0.0,
                  inclusive));
  flow->add(above(declare("stokes_number", ParameterType::real,
                          "St = rho gdot d_s^2 / eta_f, sets the density instead of particles.density"),
                  0.0, exclusive));
  specs.push_back(of(declare("flow", ParameterType::section, "the imposed shear flow", "{}"), flow));

  auto integrator = std::make_shared<ParameterSchema>("integrator", "velocity Verlet");
  integrator->add(above(declare("timestep", ParameterType::real_or_auto,
                                "time step; auto = safety * min(t_c/50, 0.1 tau_drag, 0.1 tau_v, 0.1 m_eff/gamma_n), then adapted to the "
                                "motion (integrator.adapt)",
                                "auto"),
                        0.0, exclusive));
  integrator->add(below(above(declare("safety", ParameterType::real,
                                      "factor on the auto time step: below 1 for accuracy, above 1 for speed, up to "
                                      "the stability limit of the limiting scale (5 for t_c/50 and for 0.1 tau_v; "
                                      "docs/speed-accuracy.md)",
                                      "1"),
                              0.0, exclusive),
                        20.0, inclusive));
  integrator->add(declare("adapt", ParameterType::boolean,
                          "with timestep auto: halve the step while a particle moves more than 1% of its diameter "
                          "per step relative to the flow, double it back when the motion allows (at most down to "
                          "1/1024 of the auto step; every change is recorded in the output)",
                          "true"));
  integrator->add(declare("allow_unstable", ParameterType::boolean,
                          "accept a fixed timestep above the stability limit (t_c/10, 2 tau_drag, tau_v/2, 2 m_eff/gamma_n)", "false"));
  integrator->add(above(declare("threads", ParameterType::integer,
                                "OpenMP threads of the force loops and updates; the same count gives bitwise the same "
                                "run, other counts agree to round-off",
                                "1"),
                        1.0, inclusive));
  integrator->add(above(declare("neighbour_skin", ParameterType::real,
                                "Verlet-list skin in units of the smallest diameter: larger lists, rarer rebuilds",
                                "0.15"),
                        0.0, exclusive));
  specs.push_back(of(declare("integrator", ParameterType::section, "the time integration", "{}"), integrator));
  return specs;
}

ScenePreset dem_accuracy_preset() {
  // From the speed-accuracy study (docs/speed-accuracy.md, bench/accuracy/speed_accuracy_study.py;
  // gdot = 1, St = 0.04, gap_min 1e-2, phi 0.55-0.60, mu 1e-4 and 0.5): the lubrication model is
  // by far the largest error (`normal` gives eta_s 2.5-8x low), then k_n (1e5 against 1e6: Z
  // 0.3 low at mu = 0.5) and gap_max (0.05 against 0.1: eta_s ~20% low at mu = 1e-4). The step
  // makes no measurable difference from 0.1 to 0.5 tau_v (safety 1 to 5) and is wrong at tau_v.
  // Stiffness is in the units of the scene (eta_f gdot d_s with the defaults).
  // The stiffness follows the stress (stiffness: auto) at a target mean overlap: near jamming no
  // fixed k_n is both hard enough and affordable (docs/speed-accuracy.md, "The hard-sphere
  // limit"). The overlap is filled only where the stiffness is auto, written or filled.
  const auto values = [](const std::string& safety, const std::string& overlap, const std::string& gap_max,
                         const std::string& model) {
    return std::vector<PresetValue>{
        {"integrator.safety", safety, ""},
        {"forces.contact.stiffness", "auto", "forces.contact"},
        {"forces.contact.auto_stiffness.overlap", overlap, "forces.contact", "forces.contact.stiffness", "auto"},
        {"forces.lubrication.gap_max", gap_max, "forces.lubrication"},
        {"forces.lubrication.model", model, "forces.lubrication"},
    };
  };
  return ScenePreset{
      "accuracy",
      "speed against accuracy in one word, with the errors and costs measured in docs/speed-accuracy.md",
      {
          {"fast", "squeeze-only lubrication and a mean overlap of 1e-3 d_s: P(theta) within a few %, but eta_s "
                   "several times low",
           values("5", "1e-3", "0.05", "normal")},
          {"balanced", "a mean overlap of 1e-4 d_s: eta_s and P(theta) within the paper's error bars of the "
                       "hard-sphere limit 0.05 or more below jamming; within 0.015 of it eta_s about 20% low",
           values("5", "1e-4", "0.1", "full")},
          {"accurate", "a mean overlap of 1e-5 d_s and a 2.5x smaller step: the stiffest affordable; near "
                       "jamming not yet the limit (eta_s about 10% low at 0.015 below it)",
           values("2", "1e-5", "0.1", "full")},
      }};
}

std::vector<ComponentInfo> dem_force_terms() {
  auto contact = std::make_shared<ParameterSchema>(
      "contact", "Hookean normal contact with Coulomb friction through a tangential spring with history");
  contact->add(above(declare("stiffness", ParameterType::real_or_auto,
                             "normal spring k_n (force per overlap); auto: set from the flow during the warm-up by "
                             "auto_stiffness, then held",
                             "1e4"),
                     0.0, exclusive));
  contact->add(of(declare("auto_stiffness", ParameterType::section,
                          "with stiffness: auto, the rule that sets k_n so that an overlap statistic meets a target "
                          "(docs/physics.md, \"Stiffness that follows the stress\")"),
                  auto_stiffness_schema()));
  contact->add(above(declare("damping", ParameterType::real, "normal dashpot gamma_n (force per normal speed)", "0"),
                     0.0, inclusive));
  contact->add(below(above(declare("restitution", ParameterType::real,
                                   "instead of damping: the normal restitution e of each pair's spring-dashpot, "
                                   "gamma_n = 2 zeta sqrt(m_eff k_n) with zeta = -ln e/sqrt(pi^2 + ln^2 e) "
                                   "(e = 0: critical damping), following k_n"),
                           0.0, inclusive),
                     1.0, exclusive));
  contact->add(above(declare("damping_per_mass", ParameterType::real,
                             "instead of damping: the normal dashpot per unit reduced mass, LAMMPS gran/hooke's "
                             "gamma_n (units 1/time): each pair's gamma_n is this times its m_eff = "
                             "m_i m_j/(m_i + m_j), so zeta = damping_per_mass sqrt(m_eff/k_n)/2"),
                     0.0, inclusive));
  // Above 2/7 the tangential oscillation outpaces the normal one by sqrt(7 ratio / 2), which
  // the time-step rule does not see; at 1 it is 1.9 times faster, still well inside t_c/50.
  contact->add(below(above(declare("tangential_ratio", ParameterType::real,
                                   "k_t / k_n of the tangential spring (2/7: the tangential and normal "
                                   "oscillations of two spheres have the same period)",
                                   "0.2857142857142857"),
                           0.0, exclusive),
                     1.0, inclusive));
  contact->add(above(declare("friction", ParameterType::real,
                             "Coulomb friction coefficient mu, |F_t| <= mu |F_n|; 0: frictionless, no contact "
                             "history kept",
                             "0"),
                     0.0, inclusive));
  contact->add(above(declare("critical_load", ParameterType::real,
                             "critical load model: friction acts only while |F_n| > F_CLM (force units); "
                             "0: always",
                             "0"),
                     0.0, inclusive));
  ParameterSpec contact_cap = declare("cap", ParameterType::choice,
                                      "Coulomb bound with the critical load: full = mu |F_n| (the paper), "
                                      "reduced = mu (|F_n| - F_CLM)",
                                      "full");
  contact_cap.choices = {"full", "reduced"};
  contact->add(std::move(contact_cap));
  auto drag = std::make_shared<ParameterSchema>("drag", "Stokes drag relative to the imposed flow");
  auto lubrication = std::make_shared<ParameterSchema>(
      "lubrication", "pairwise lubrication, the leading singular Jeffrey-Onishi terms, for gaps h < gap_max abar");
  ParameterSpec lubrication_model =
      declare("model", ParameterType::choice,
              "normal: the 1/h squeeze only; full: adds the ln(abar/h) squeeze, shear, pump and rotation terms "
              "and their torques",
              "normal");
  lubrication_model.choices = {"normal", "full"};
  lubrication->add(std::move(lubrication_model));
  lubrication->add(below(above(declare("gap_min", ParameterType::real,
                                       "regularisation h_min / abar: a smaller gap (or an overlap) uses h_min "
                                       "(abar = the pair's mean radius); must be below gap_max",
                                       "1e-3"),
                               0.0, exclusive),
                         1.0, exclusive));
  lubrication->add(below(above(declare("gap_max", ParameterType::real,
                                       "cut-off h_max / abar: no force at or beyond h_max (at most 1, where "
                                       "ln(abar/h) turns negative)",
                                       "0.05"),
                               0.0, exclusive),
                         1.0, inclusive));
  return {
      ComponentInfo{"contact",
                    "Hookean normal contact F = -k_n delta n, optional normal dashpot, and friction: tangential "
                    "spring F_t = -k_t s with history, Coulomb cap mu |F_n|, critical load model",
                    contact},
      ComponentInfo{"drag", "Stokes drag -3 pi eta_f d (v - u_inf) and torque -pi eta_f d^3 (omega - omega_inf)",
                    drag},
      ComponentInfo{"lubrication",
                    "squeeze -6 pi eta_f (a_i a_j/(a_i + a_j))^2/h_eff (v_ij . n) n, h_eff = max(h, h_min), "
                    "for h < h_max; model full adds the log terms",
                    lubrication},
  };
}

}  // namespace thicket::physics
