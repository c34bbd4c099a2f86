// Turns a validated scene into a DemModule.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <sstream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/simulation_error.hpp"
#include "thicket/physics/compression_packer.hpp"
#include "thicket/physics/contact_force.hpp"
#include "thicket/physics/dem_scene.hpp"
#include "thicket/physics/final_state.hpp"
#include "thicket/physics/lubrication_force.hpp"
#include "thicket/physics/random_insertion_packer.hpp"
#include "thicket/physics/species_mix.hpp"
#include "thicket/physics/stokes_drag.hpp"
#include "thicket/physics/spatial_order.hpp"
#include "thicket/physics/timestep_rule.hpp"

namespace thicket::physics {
namespace {

using Facts = std::vector<std::pair<std::string, std::string>>;

// The particles before masses, the box they live in, and the key that set the box (for errors).
struct InitialState {
  std::vector<ParticleSeed> seeds;
  Vec3 box_size = Vec3::Ones();
  double shear_offset = 0.0;
  std::vector<TangentialSpring> springs;  // the contact history of a restart
  const Settings* box_owner = nullptr;
  std::string box_key;
  std::string box_remedy;  // what to change when the box is too small (for the error message)
};

InitialState packed_state(const Settings& scene, const Settings& particles, Facts& facts) {
  // Species ascending by diameter, each with its volume share.
  std::vector<double> diameters = particles.reals("diameters");
  std::vector<double> ratios = particles.has("volume_ratio") ? particles.reals("volume_ratio")
                                                             : std::vector<double>(diameters.size(), 1.0);
  std::vector<std::size_t> order(diameters.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return diameters[a] < diameters[b]; });
  std::vector<double> sorted_diameters;
  std::vector<double> sorted_ratios;
  for (const std::size_t k : order) {
    sorted_diameters.push_back(diameters[k]);
    sorted_ratios.push_back(ratios[k]);
  }
  const auto total = static_cast<std::size_t>(particles.integer("count"));
  const std::vector<std::size_t> counts = species_counts(total, sorted_diameters, sorted_ratios);
  // Under a compression the packing is made at its start and compressed to volume_fraction.
  const double phi = scene.has("compression") ? scene.section("compression").real("start")
                                              : scene.real("volume_fraction");
  const double side = cubic_box_side(counts, sorted_diameters, phi);

  std::vector<double> per_sphere;
  for (std::size_t k = 0; k < counts.size(); ++k) per_sphere.insert(per_sphere.end(), counts[k], sorted_diameters[k]);

  InitialState state;
  state.box_size = Vec3::Constant(side);
  state.box_owner = &particles;
  state.box_key = "count";
  state.box_remedy = "more particles or a lower volume_fraction";
  const auto seed = static_cast<std::uint64_t>(scene.integer("seed"));
  std::vector<Vec3> centres;
  const bool dilute = phi <= RandomInsertionPacker::reachable_volume_fraction;
  std::string packing;
  try {
    if (dilute) {
      centres = RandomInsertionPacker(seed).pack(per_sphere, state.box_size);
      packing = "random sequential insertion, seed " + std::to_string(seed);
    } else {
      CompressedPacking compressed = CompressionPacker(seed).pack(per_sphere, state.box_size);
      centres = std::move(compressed.centres);
      packing = "growth from random insertion with FIRE relaxation, seed " + std::to_string(seed) +
                ", largest overlap " + number_text(compressed.max_overlap_fraction) + " of a diameter";
    }
  } catch (const PackingError& error) {
    scene.fail("volume_fraction", "a volume fraction the packing reaches with seed " + std::to_string(seed) +
                                      " (try another seed or a lower volume_fraction)",
               number_text(phi) + " (" + error.what() + ")");
  }
  // Start in the imposed flow: the affine velocity and the fluid's rotation. Ids follow a
  // spatial order (slabs across the gradient, spatial_order.hpp), so that neighbours are near
  // each other in memory at any N, and ids still ascend with the index.
  const SimpleShearFlow flow{scene.section("flow").real("shear_rate")};
  const std::vector<std::size_t> placement = spatial_order(centres, state.box_size, sorted_diameters.back());
  state.seeds.resize(total);
  for (std::size_t k = 0; k < total; ++k) {
    const std::size_t from = placement[k];
    state.seeds[k] = {k, per_sphere[from], centres[from], flow.velocity_at(centres[from]), flow.angular_velocity()};
  }
  std::ostringstream species;
  species << total << " (";
  for (std::size_t k = 0; k < counts.size(); ++k) species << (k ? ", " : "") << counts[k] << " of d = " << sorted_diameters[k];
  species << ")";
  facts.emplace_back("particles", species.str());
  facts.emplace_back("packing", packing);
  return state;
}

InitialState explicit_state(const Settings& scene, const Settings& particles, Facts& facts) {
  InitialState state;
  state.box_owner = &scene.section("box");
  state.box_key = "size";
  state.box_remedy = "a larger box.size";
  state.box_size = state.box_owner->vector3("size");
  std::uint64_t id = 0;
  for (const Settings& item : particles.sections("explicit")) {
    state.seeds.push_back({id++, item.real("diameter"), item.vector3("position"), item.vector3("velocity"),
                           item.vector3("angular_velocity")});
  }
  facts.emplace_back("particles", std::to_string(state.seeds.size()) + " (explicit)");
  return state;
}

InitialState restart_state(const Settings& particles, Facts& facts) {
  const std::string path = particles.text("from");
  InitialState state;
  try {
    FinalState final_state = read_final_state(path);
    state.seeds = std::move(final_state.particles);
    state.box_size = final_state.box_size;
    state.shear_offset = final_state.shear_offset;
    state.springs = std::move(final_state.springs);
  } catch (const std::exception& error) {
    particles.fail("from", "a thicket output file with a /final/ state", error.what());
  }
  if (state.seeds.empty()) particles.fail("from", "a /final/ state with particles", "none");
  if (!(state.box_size.minCoeff() > 0.0)) particles.fail("from", "a positive /final/box_size", "not positive");
  if (!state.box_size.allFinite()) particles.fail("from", "a finite /final/box_size", "a non-finite one");
  // A NaN offset would put every image at NaN: no pair would ever be found, and the run would
  // report a contact stress of zero throughout instead of failing.
  if (!std::isfinite(state.shear_offset)) {
    particles.fail("from", "a finite Lees-Edwards offset (/final/ attribute shear_offset)", number_text(state.shear_offset));
  }
  std::set<std::uint64_t> ids;
  for (const ParticleSeed& seed : state.seeds) {
    if (!(seed.diameter > 0.0) || !std::isfinite(seed.diameter) || !seed.position.allFinite() ||
        !seed.velocity.allFinite() || !seed.angular_velocity.allFinite()) {
      particles.fail("from", "finite positions, velocities, spins and diameters > 0 in /final/",
                     "bad values for particle " + std::to_string(seed.id));
    }
    if (!ids.insert(seed.id).second) {
      particles.fail("from", "one entry per particle id in /final/id", "id " + std::to_string(seed.id) + " twice");
    }
  }
  for (const TangentialSpring& spring : state.springs) {
    for (const std::uint64_t id : {spring.id_i, spring.id_j}) {
      if (ids.count(id) == 0) {
        particles.fail("from", "springs in /final/contacts between particles of /final/id",
                       "a spring naming particle " + std::to_string(id) + ", which /final/id does not hold");
      }
    }
  }
  state.box_owner = &particles;
  state.box_key = "from";
  state.box_remedy = "a larger system to start from";
  facts.emplace_back("particles", std::to_string(state.seeds.size()) + " (from " + path + ")");
  // The forces of the first step are evaluated anew from /final/'s full-step velocities, where
  // the run that wrote it had its half-step ones: a new run, within O(dt) of the old one's
  // continuation with velocity-dependent forces, not bitwise (`--resume` is exact).
  facts.emplace_back("restart", "a new run from the /final/ state of " + path +
                                    "; with drag, lubrication or a dashpot it differs from the old run's continuation "
                                    "by O(dt) (forces re-evaluated from full-step velocities); thicket run --resume "
                                    "continues a run exactly");
  return state;
}

double smallest_diameter(const std::vector<ParticleSeed>& seeds) {
  double d = seeds.front().diameter;
  for (const ParticleSeed& seed : seeds) d = std::min(d, seed.diameter);
  return d;
}

}  // namespace

std::unique_ptr<DemModule> make_dem_module(const Settings& scene) {
  const Settings& particles_settings = scene.section("particles");
  const Settings& flow = scene.section("flow");
  const Settings& integrator = scene.section("integrator");
  const Settings& forces = scene.section("forces");
  const double shear_rate = flow.real("shear_rate");
  const double viscosity = scene.section("fluid").real("viscosity");

  Facts facts;
  InitialState initial = particles_settings.has("count")      ? packed_state(scene, particles_settings, facts)
                         : particles_settings.has("explicit") ? explicit_state(scene, particles_settings, facts)
                                                              : restart_state(particles_settings, facts);
  const double d_s = smallest_diameter(initial.seeds);

  // St = rho gdot d_s^2 / eta_f (docs/physics.md, "Units").
  const double density = flow.has("stokes_number")
                             ? flow.real("stokes_number") * viscosity / (shear_rate * d_s * d_s)
                             : particles_settings.real("density");
  ParticleSystem particles = make_particles(initial.seeds, density);
  facts.emplace_back("density", number_text(density));
  if (shear_rate > 0.0) facts.emplace_back("stokes_number", number_text(density * shear_rate * d_s * d_s / viscosity));

  std::vector<std::unique_ptr<ForceTerm>> terms;
  TimescaleInputs scales_in;
  scales_in.smallest_mass = *std::min_element(particles.mass.begin(), particles.mass.end());
  scales_in.smallest_diameter = d_s;
  scales_in.shear_rate = shear_rate;
  if (forces.has("contact")) {
    const Settings& contact = forces.section("contact");
    ContactParameters parameters;
    parameters.stiffness = contact.is_auto("stiffness") ? contact.section("auto_stiffness").real("initial")
                                                        : contact.real("stiffness");
    parameters.damping = contact.real("damping");
    if (contact.has("restitution")) parameters.damping_ratio = damping_ratio_of_restitution(contact.real("restitution"));
    if (contact.has("damping_per_mass")) parameters.damping_per_mass = contact.real("damping_per_mass");
    parameters.tangential_ratio = contact.real("tangential_ratio");
    parameters.friction = contact.real("friction");
    parameters.critical_load = contact.real("critical_load");
    parameters.cap = contact.text("cap") == "reduced" ? FrictionCap::reduced : FrictionCap::full;
    auto contact_term = std::make_unique<ContactForce>(parameters);
    // A restart continues the springs of /final/contacts (a frictionless term keeps none).
    try {
      contact_term->restore_springs(initial.springs);
    } catch (const std::invalid_argument& error) {
      particles_settings.fail("from", "a consistent /final/contacts", error.what());
    }
    if (contact_term->frictional() && !initial.springs.empty()) {
      facts.emplace_back("contact_history", std::to_string(initial.springs.size()) +
                                                " tangential springs continued from " + particles_settings.text("from"));
    }
    terms.push_back(std::move(contact_term));
    scales_in.contact_stiffness = parameters.stiffness;
    scales_in.contact_damping = parameters.damping;
    scales_in.contact_damping_ratio = parameters.damping_ratio;
    scales_in.contact_damping_per_mass = parameters.damping_per_mass;
  }
  if (forces.has("drag")) {
    terms.push_back(std::make_unique<StokesDrag>(viscosity));
    scales_in.drag_viscosity = viscosity;
  }
  double lubrication_reach = 0.0;  // the neighbour reach the lubrication term needs (0 without it)
  if (forces.has("lubrication")) {
    const Settings& lubrication = forces.section("lubrication");
    LubricationParameters parameters;
    parameters.model = lubrication.text("model") == "full" ? LubricationModel::full : LubricationModel::normal;
    parameters.viscosity = viscosity;
    parameters.gap_min = lubrication.real("gap_min");
    parameters.gap_max = lubrication.real("gap_max");
    if (!(parameters.gap_min < parameters.gap_max)) {
      lubrication.fail("gap_min", "gap_min < gap_max (" + number_text(parameters.gap_max) + ")",
                       number_text(parameters.gap_min));
    }
    const double largest_radius = *std::max_element(particles.radius.begin(), particles.radius.end());
    auto term = std::make_unique<LubricationForce>(parameters, largest_radius);
    lubrication_reach = *term->pair_reach();
    terms.push_back(std::move(term));
    // tau_v for every pair of the sizes present (species ranks are 0..K-1, one mass per size).
    scales_in.lubrication = LubricationTimescaleInputs{viscosity, parameters.gap_min,
                                                       parameters.model == LubricationModel::full};
    std::vector<SphereSpecies> species;
    for (std::size_t k = 0; k < particles.size(); ++k) {
      if (particles.species[k] >= species.size()) species.resize(particles.species[k] + std::size_t{1});
      species[particles.species[k]] = SphereSpecies{particles.radius[k], particles.mass[k]};
    }
    scales_in.species = std::move(species);
  }

  const std::vector<Timescale> scales = model_timescales(scales_in);
  const std::optional<double> fixed =
      integrator.is_auto("timestep") ? std::nullopt : std::optional<double>(integrator.real("timestep"));
  const TimestepChoice choice = choose_timestep(scales, fixed, integrator.real("safety"));
  if (!fixed && choice.stable_limit && choice.timestep > *choice.stable_limit * (1.0 + 1e-12)) {
    integrator.fail("safety",
                    "safety <= " + number_text(integrator.real("safety") * *choice.stable_limit / choice.timestep) +
                        " (the auto step " + number_text(choice.timestep) + " would pass the stability limit " +
                        number_text(*choice.stable_limit) + " set by the " + choice.stable_limit_scale + ")",
                    number_text(integrator.real("safety")));
  }
  // A step written as the limit itself (e.g. 0.5 tau_v to six digits) is accepted: 1e-6 relative slack.
  if (fixed && choice.stable_limit && *fixed > *choice.stable_limit * (1.0 + 1e-6) &&
      !integrator.boolean("allow_unstable")) {
    integrator.fail("timestep",
                    "timestep <= " + number_text(*choice.stable_limit) + " (the stability limit set by the " +
                        choice.stable_limit_scale + "; use auto, a smaller step, or integrator.allow_unstable: true)",
                    number_text(*fixed));
  }
  const bool adaptive = choice.automatic && integrator.boolean("adapt");
  const AdaptiveTimestepSettings adaptive_settings{.ceiling = choice.timestep};
  // The facts of the step: the time scales, the step, its rule and its limit. With
  // `stiffness: auto` they are written again at the k_n the rule holds (DemModule::facts).
  const auto step_facts = [safety = integrator.real("safety"), adaptive, adaptive_settings](
                              const TimescaleInputs& inputs, const std::vector<Timescale>& model_scales,
                              const TimestepChoice& chosen) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const Timescale& scale : model_scales) {
      out.emplace_back(scale.key, number_text(scale.value) + " (" + scale.name + ")");
    }
    if (const std::optional<OverlapDamping> damping = overlap_damping(inputs)) {
      // Said because nothing else shows it: at a fixed Stokes number a stiffer k_n makes the
      // contacts bounce, and frictional flows then leave the overdamped limit.
      out.emplace_back("contact_damping",
                       "damping ratio " + number_text(damping->damping_ratio) + ", restitution " +
                           number_text(damping->restitution) +
                           " (two small spheres in overlap, damped by the lubrication at h_min, a contact dashpot "
                           "and the drag, as the scene has them; below about 0.5 stiff frictional contacts bounce "
                           "and the flow is not the overdamped one: docs/speed-accuracy.md, \"Inertia\")");
    }
    out.emplace_back("timestep", number_text(chosen.timestep));
    out.emplace_back("timestep_rule",
                     chosen.automatic ? "auto: safety " + number_text(safety) + " x " +
                                            number_text(chosen.limiting_fraction) + " x the " + chosen.limiting_scale +
                                            (adaptive ? "; adapting: halved while a particle moves more than " +
                                                            number_text(adaptive_settings.target_step_fraction) +
                                                            " of its diameter per step relative to the flow, down "
                                                            "to 2^-" +
                                                            std::to_string(adaptive_settings.max_halvings) +
                                                            " of it"
                                                      : "")
                                      : "fixed");
    if (chosen.stable_limit) {
      out.emplace_back("timestep_limit", number_text(*chosen.stable_limit) + " (" + chosen.stable_limit_scale + ")");
    }
    return out;
  };
  for (auto& fact : step_facts(scales_in, scales, choice)) facts.push_back(std::move(fact));

  DemOptions options;
  if (forces.has("contact") && forces.section("contact").is_auto("stiffness")) {
    const Settings& rule = forces.section("contact").section("auto_stiffness");
    StiffnessRuleSettings settings;
    settings.target_overlap = rule.real("overlap");
    settings.statistic = rule.text("statistic") == "max" ? OverlapStatistic::max : OverlapStatistic::mean;
    settings.initial_stiffness = rule.real("initial");
    settings.window_strain = rule.real("window");
    settings.until_strain = stiffness_settle_strain(scene);
    settings.tolerance = rule.real("tolerance");
    settings.smallest_stiffness = rule.real("smallest");
    settings.largest_stiffness = rule.real("largest");
    options.stiffness_rule = settings;
    // The same time scales with the contact time of another k_n, and the auto step they give.
    const auto inputs_at = [scales_in](double stiffness) {
      TimescaleInputs inputs = scales_in;
      inputs.contact_stiffness = stiffness;
      return inputs;
    };
    options.timestep_for_stiffness = [inputs_at, safety = integrator.real("safety")](double stiffness) {
      return choose_timestep(model_timescales(inputs_at(stiffness)), std::nullopt, safety).timestep;
    };
    options.step_facts_for_stiffness = [inputs_at, safety = integrator.real("safety"), step_facts](double stiffness) {
      const TimescaleInputs inputs = inputs_at(stiffness);
      const std::vector<Timescale> at_stiffness = model_timescales(inputs);
      return step_facts(inputs, at_stiffness, choose_timestep(at_stiffness, std::nullopt, safety));
    };
  }
  Vec3 final_box_size = initial.box_size;
  if (scene.has("compression")) {
    const Settings& compression = scene.section("compression");
    double solid = 0.0;
    for (const double a : particles.radius) solid += (4.0 / 3.0) * std::numbers::pi * a * a * a;
    const double start = solid / initial.box_size.prod();
    const double end = scene.real("volume_fraction");
    if (!(end > start)) {
      scene.fail("volume_fraction", "a volume fraction above the initial state's " + number_text(start) +
                                        " (the compression only compresses)",
                 number_text(end));
    }
    options.compression.emplace(initial.box_size, start, end, compression.real("rate"));
    final_box_size = options.compression->end_size();
    // With particles.count the scene check knew the start; a restart's is known only now.
    if (!particles_settings.has("count")) {
      const double end_strain = options.compression->end_strain();
      const Settings& run = scene.section("run");
      if (run.has("strain") && run.real("strain") < end_strain) {
        run.fail("strain", "a run at least as long as the compression (to strain " + number_text(end_strain) + ")",
                 number_text(run.real("strain")));
      }
      check_observers_start_after(scene, end_strain,
                                  "the compression to volume_fraction " + number_text(end) + " ends there");
    }
  }
  options.timestep = choice.timestep;
  if (adaptive) options.adaptive = adaptive_settings;
  options.fluid_viscosity = viscosity;
  options.threads = static_cast<int>(integrator.integer("threads"));
  options.neighbour_skin = integrator.real("neighbour_skin");
  options.facts = std::move(facts);
  const bool has_pair_term = forces.has("contact") || forces.has("lubrication");
  if (has_pair_term) {
    const double largest = 2.0 * *std::max_element(particles.radius.begin(), particles.radius.end());
    const double needed = 2.0 * (largest + lubrication_reach + options.neighbour_skin * d_s);
    if (final_box_size.minCoeff() < needed) {
      initial.box_owner->fail(initial.box_key,
                              "a box at least " + number_text(needed) +
                                  " wide (twice the largest diameter plus the lubrication reach and the neighbour "
                                  "skin) for periodic pair forces (use " + initial.box_remedy + ")",
                              "smallest side " + number_text(final_box_size.minCoeff()) +
                                  (scene.has("compression") ? " (after the compression)" : ""));
    }
  }
  try {
    return std::make_unique<DemModule>(std::move(particles), LeesEdwardsBox(initial.box_size, shear_rate, initial.shear_offset),
                                       std::move(terms), std::move(options));
  } catch (const SimulationError& error) {
    scene.fail("particles", "an initial state within the blow-up bounds", error.what());
  }
}

}  // namespace thicket::physics
