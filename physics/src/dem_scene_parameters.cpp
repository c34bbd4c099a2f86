// The DEM's scene keys, declared once.
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "thicket/physics/dem_scene.hpp"
#include "thicket/physics/compression_packer.hpp"
#include "thicket/physics/random_insertion_packer.hpp"

namespace thicket::physics {
namespace {

std::shared_ptr<const ParameterSchema> explicit_particle_schema() {
  auto item = std::make_shared<ParameterSchema>("explicit particle", "one sphere placed by hand");
  item->add(declare("position", ParameterType::vector3, "centre [x, y, z] inside the box (length units d_s)").is_required());
  item->add(declare("diameter", ParameterType::real, "diameter (length units d_s)").is_required().greater_than(0.0));
  item->add(declare("velocity", ParameterType::vector3, "initial lab-frame velocity").defaults_to("[0, 0, 0]"));
  item->add(declare("angular_velocity", ParameterType::vector3, "initial angular velocity").defaults_to("[0, 0, 0]"));
  return item;
}

std::shared_ptr<const ParameterSchema> particles_schema() {
  auto particles = std::make_shared<ParameterSchema>(
      "particles", "the spheres: a number to pack (count), a list (explicit), or a previous run's final state (from)");
  particles->add(declare("count", ParameterType::integer,
                         "number of spheres to pack randomly in a cube sized by volume_fraction")
                     .at_least(1.0)
                     .at_most(max_particle_count));
  particles->add(declare("diameters", ParameterType::real_list,
                         "the species' diameters with count (length units: the smallest is d_s)")
                     .defaults_to("[1, 1.4]")
                     .greater_than(0.0)
                     .with_items(1));
  particles->add(declare("volume_ratio", ParameterType::real_list,
                         "total volume of each species, relative, same length as diameters (default: equal volumes)")
                     .greater_than(0.0)
                     .with_items(1));
  particles->add(declare("explicit", ParameterType::section_list, "spheres given one by one (needs a top-level box)")
                     .of(explicit_particle_schema())
                     .with_items(1));
  particles->add(declare("from", ParameterType::path,
                         "a previous run's output file (.h5): start from its /final/ state and box"));
  particles->add(declare("density", ParameterType::real,
                         "particle density rho (mass units eta_f d_s / gdot); or set flow.stokes_number")
                     .defaults_to("1")
                     .greater_than(0.0));
  particles->exactly_one_of({"count", "explicit", "from"});
  return particles;
}

}  // namespace

ParameterBinding<MultipleTimestepParameters> multiple_timestep_binding() {
  using P = MultipleTimestepParameters;
  ParameterBinding<P> respa("multiple_timestep",
                            "r-RESPA (Tuckerman, Berne & Martyna 1992): one force term on substeps, the others once per "
                            "step (docs/physics.md, \"Multiple time steps\")");
  respa.text(&P::inner, "inner",
             "the force term on the inner step (the stiffest: its time scale sets the substep); every other term "
             "acts once per step, which then follows their time scales alone");
  respa.choice(&P::touching_pairs, "touching_pairs",
               "inner: the normal lubrication of the touching pairs (in overlap at h_min: the contacts' only "
               "dashpot) acts on the substeps with the contacts, its other parts once per step; outer: the whole "
               "lubrication once per step (the contacts' damping then comes in kicks one step apart)",
               {{"inner", TouchingPairsStep::inner}, {"outer", TouchingPairsStep::outer}});
  respa
      .real_or_auto(&P::inner_timestep, &P::inner_timestep_is_auto, "inner_timestep",
                    "the largest substep; auto = integrator.safety x the inner term's auto step (t_c/50 for contact); "
                    "a step has the fewest equal substeps that fit")
      .greater_than(0.0);
  return respa;
}

ParameterBinding<IntegratorParameters> integrator_binding() {
  using P = IntegratorParameters;
  ParameterBinding<P> integrator("integrator", "velocity Verlet");
  integrator
      .real_or_auto(&P::timestep, &P::timestep_is_auto, "timestep",
                    "time step; auto = safety * min(t_c/50, 0.1 tau_drag, 0.1 tau_v, 0.1 m_eff/gamma_n), then adapted "
                    "to the motion (integrator.adapt)")
      .greater_than(0.0);
  integrator
      .real(&P::safety, "safety",
            "factor on the auto time step: below 1 for accuracy, above 1 for speed, up to the stability limit of the "
            "limiting scale (5 for t_c/50 and for 0.1 tau_v; docs/speed-accuracy.md)")
      .greater_than(0.0)
      .at_most(20.0);
  integrator.flag(&P::adapt, "adapt",
                  "with timestep auto: halve the step while a particle moves more than 1% of its diameter per step "
                  "relative to the flow, double it back when the motion allows (at most down to 1/1024 of the auto "
                  "step; every change is recorded in the output)");
  integrator.flag(&P::allow_unstable, "allow_unstable",
                  "accept a fixed timestep above the stability limit (t_c/10, 2 tau_drag, tau_v/2, 2 m_eff/gamma_n)");
  integrator
      .integer(&P::threads, "threads",
               "OpenMP threads of the force loops and updates; the same count gives bitwise the same run, other "
               "counts agree to round-off")
      .at_least(1.0);
  integrator
      .real(&P::neighbour_skin, "neighbour_skin",
            "Verlet-list skin in units of the smallest diameter: larger lists, rarer rebuilds")
      .greater_than(0.0);
  integrator.section(&P::multiple_timestep, multiple_timestep_binding(), "multiple_timestep",
                     "absent: one step for every force term; present: the inner term on substeps of the step (with "
                     "timestep auto the step then follows the other terms' time scales)");
  return integrator;
}

std::vector<ParameterSpec> dem_scene_parameters() {
  std::vector<ParameterSpec> specs;
  specs.push_back(declare("particles", ParameterType::section, "the spheres").of(particles_schema()).is_required());

  auto box = std::make_shared<ParameterSchema>("box", "the periodic Lees-Edwards box, for particles.explicit");
  box->add(declare("size", ParameterType::vector3, "[Lx, Ly, Lz]: flow, gradient, vorticity").is_required().greater_than(0.0));
  specs.push_back(declare("box", ParameterType::section, "the box, required with particles.explicit").of(box));

  std::ostringstream phi_doc;
  phi_doc << "solid volume fraction phi of the packed cube, with particles.count: random insertion up to "
          << RandomInsertionPacker::reachable_volume_fraction << ", growth with FIRE relaxation up to "
          << CompressionPacker::reachable_volume_fraction;
  specs.push_back(declare("volume_fraction", ParameterType::real, phi_doc.str()).greater_than(0.0).less_than(0.74));

  auto compression = std::make_shared<ParameterSchema>(
      "compression", "compression under shear: the box shrinks while the suspension flows, the volume fraction "
                     "rising linearly with strain to volume_fraction, then held");
  compression->add(declare("start", ParameterType::real,
                           "with particles.count: the volume fraction packed at strain 0 (at most the packing's "
                           "limit); with particles.from, that state's own")
                       .greater_than(0.0)
                       .at_most(CompressionPacker::reachable_volume_fraction));
  compression->add(declare("rate", ParameterType::real,
                           "d phi / d strain: slow enough for the flow to stay steady (docs/physics.md, \"Reaching "
                           "jamming\")")
                       .is_required()
                       .greater_than(0.0));
  specs.push_back(declare("compression", ParameterType::section,
                          "reach volume_fraction by compressing under shear (beyond the packing's limit)")
                      .of(compression));

  auto fluid = std::make_shared<ParameterSchema>("fluid", "the suspending fluid");
  fluid->add(declare("viscosity", ParameterType::real, "eta_f (the viscosity unit)").defaults_to("1").greater_than(0.0));
  specs.push_back(declare("fluid", ParameterType::section, "the suspending fluid").of(fluid).defaults_to("{}"));

  auto flow = std::make_shared<ParameterSchema>("flow", "the imposed simple shear u = gdot y x_hat");
  flow->add(declare("shear_rate", ParameterType::real, "gdot (the inverse time unit); 0: no flow")
                .defaults_to("1")
                .at_least(0.0));
  flow->add(declare("stokes_number", ParameterType::real,
                    "St = rho gdot d_s^2 / eta_f, sets the density instead of particles.density")
                .greater_than(0.0));
  specs.push_back(declare("flow", ParameterType::section, "the imposed shear flow").of(flow).defaults_to("{}"));

  specs.push_back(
      declare("integrator", ParameterType::section, "the time integration").of(integrator_binding().schema()).defaults_to("{}"));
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

}  // namespace thicket::physics
