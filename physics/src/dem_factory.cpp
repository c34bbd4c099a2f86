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
#include "thicket/physics/builtin_force_terms.hpp"
#include "thicket/physics/compression_packer.hpp"
#include "thicket/physics/dem_scene.hpp"
#include "thicket/physics/final_state.hpp"
#include "thicket/physics/force_term_registry.hpp"
#include "thicket/physics/random_insertion_packer.hpp"
#include "thicket/physics/species_mix.hpp"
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

InitialState initial_state(const Settings& scene, Facts& facts) {
  const Settings& particles = scene.section("particles");
  if (particles.has("count")) return packed_state(scene, particles, facts);
  if (particles.has("explicit")) return explicit_state(scene, particles, facts);
  return restart_state(particles, facts);
}

// rho from particles.density, or from the Stokes number St = rho gdot d_s^2 / eta_f
// (docs/physics.md, "Units").
double particle_density(const Settings& scene, double d_s, double shear_rate, double viscosity) {
  const Settings& flow = scene.section("flow");
  return flow.has("stokes_number") ? flow.real("stokes_number") * viscosity / (shear_rate * d_s * d_s)
                                   : scene.section("particles").real("density");
}

// Every sphere size present, by species rank (0..K-1, one mass per size).
std::vector<SphereSpecies> sphere_species(const ParticleSystem& particles) {
  std::vector<SphereSpecies> species;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    if (particles.species[k] >= species.size()) species.resize(particles.species[k] + std::size_t{1});
    species[particles.species[k]] = SphereSpecies{particles.radius[k], particles.mass[k]};
  }
  return species;
}

// A restart continues the tangential springs of /final/contacts in the term that keeps them
// (a frictionless scene keeps none).
void continue_springs(std::vector<std::unique_ptr<ForceTerm>>& terms, const InitialState& initial,
                      const Settings& particles, Facts& facts) {
  for (const std::unique_ptr<ForceTerm>& term : terms) {
    try {
      if (term->restore_tangential_springs(initial.springs) && !initial.springs.empty()) {
        facts.emplace_back("contact_history", std::to_string(initial.springs.size()) +
                                                  " tangential springs continued from " + particles.text("from"));
      }
    } catch (const std::invalid_argument& error) {
      particles.fail("from", "a consistent /final/contacts", error.what());
    }
  }
}

// The facts of the step: the time scales, the step, its rule and its limit.
Facts step_facts(const TimescaleInputs& inputs, const std::vector<Timescale>& model_scales, const TimestepChoice& chosen,
                 double safety, bool adaptive, const AdaptiveTimestepSettings& adaptive_settings) {
  Facts out;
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
                                                          std::to_string(adaptive_settings.max_halvings) + " of it"
                                                    : "")
                                    : "fixed");
  if (chosen.stable_limit) {
    out.emplace_back("timestep_limit", number_text(*chosen.stable_limit) + " (" + chosen.stable_limit_scale + ")");
  }
  return out;
}

// The step from the terms' time scales: auto, or the scene's fixed one checked against the
// stability limit. Sets the options' step, adaptive policy and (with a stiffness rule) the
// step as a function of k_n; appends the step's facts.
// The time-scale inputs of `terms` alone (with the particles' sizes and the flow of `base`).
TimescaleInputs timescales_of(const TimescaleInputs& base, const std::vector<const ForceTerm*>& terms) {
  TimescaleInputs inputs;
  inputs.smallest_mass = base.smallest_mass;
  inputs.smallest_diameter = base.smallest_diameter;
  inputs.shear_rate = base.shear_rate;
  inputs.species = base.species;
  for (const ForceTerm* term : terms) term->describe_timescales(inputs);
  return inputs;
}

// The same time scales at another k_n (where a term gives one): the step follows k_n.
TimescaleInputs at_stiffness(TimescaleInputs inputs, double stiffness) {
  if (inputs.contact_stiffness) inputs.contact_stiffness = stiffness;
  return inputs;
}

// integrator.multiple_timestep: which terms are inner, and the substep from their time scales
// (auto, or the scene's checked against their stability limit). Returns the time-scale inputs
// of the outer terms, from which the step itself is chosen.
TimescaleInputs choose_substep(const Settings& integrator_settings, const IntegratorParameters& integrator,
                               const TimescaleInputs& all, const std::vector<std::unique_ptr<ForceTerm>>& terms,
                               DemOptions& options, Facts& facts) {
  const MultipleTimestepParameters& multiple = *integrator.multiple_timestep;
  const Settings& section = integrator_settings.section("multiple_timestep");
  std::vector<const ForceTerm*> inner;
  std::vector<const ForceTerm*> outer;
  std::vector<std::string> split;  // terms whose touching pairs go with the inner term
  std::string names;
  for (const std::unique_ptr<ForceTerm>& term : terms) {
    (term->name() == multiple.inner ? inner : outer).push_back(term.get());
    names += (names.empty() ? "" : ", ") + std::string(term->name());
  }
  if (multiple.touching_pairs == TouchingPairsStep::inner && !inner.empty()) {
    for (const ForceTerm* term : outer) {
      if (term->splits_at_contact()) split.emplace_back(term->name());
    }
  }
  for (const std::unique_ptr<ForceTerm>& term : terms) {
    if (term->has_implicit_forces()) {
      section.fail("inner",
                   "no multiple time steps with a term solved implicitly (" + std::string(term->name()) +
                       ": the implicit squeeze has no tau_v limit to lift; use one or the other)",
                   multiple.inner);
    }
  }
  if (inner.empty()) {
    section.fail("inner", "one of the scene's force terms (" + (names.empty() ? std::string("none") : names) + ")",
                 multiple.inner);
  }
  if (outer.empty()) {
    section.fail("inner", "a scene with a force term besides the inner one (multiple time steps need an outer term)",
                 multiple.inner + ", the only term");
  }
  // The inner step also resolves the split terms' scales (their touching pairs are on it).
  std::vector<const ForceTerm*> on_substeps = inner;
  for (const ForceTerm* term : outer) {
    if (std::find(split.begin(), split.end(), term->name()) != split.end()) on_substeps.push_back(term);
  }
  const TimescaleInputs inner_inputs = timescales_of(all, on_substeps);
  const std::vector<Timescale> inner_scales = model_timescales(inner_inputs);
  const std::optional<double> fixed =
      multiple.inner_timestep_is_auto ? std::nullopt : std::optional<double>(multiple.inner_timestep);
  const TimestepChoice choice = choose_timestep(inner_scales, fixed, integrator.safety);
  if (fixed && choice.stable_limit && *fixed > *choice.stable_limit * (1.0 + 1e-6) && !integrator.allow_unstable) {
    section.fail("inner_timestep",
                 "inner_timestep <= " + number_text(*choice.stable_limit) + " (the stability limit set by the " +
                     choice.stable_limit_scale + "; use auto, a smaller substep, or integrator.allow_unstable: true)",
                 number_text(*fixed));
  }
  MultipleTimestepOptions& chosen = options.multiple_timestep.emplace();
  chosen.inner_terms = {multiple.inner};
  chosen.split_terms = split;
  chosen.substep_limit = choice.timestep;
  if (options.stiffness_rule && !fixed && inner_inputs.contact_stiffness) {
    chosen.substep_limit_for_stiffness = [inner_inputs, safety = integrator.safety](double stiffness) {
      return choose_timestep(model_timescales(at_stiffness(inner_inputs, stiffness)), std::nullopt, safety).timestep;
    };
  }
  facts.emplace_back("substep_rule",
                     choice.automatic ? "auto: safety " + number_text(integrator.safety) + " x " +
                                            number_text(choice.limiting_fraction) + " x the " + choice.limiting_scale +
                                            " (of the terms on the substeps: " + multiple.inner +
                                            (split.empty() ? std::string() : ", the touching pairs of the " + split.front()) + ")"
                                      : "fixed: at most " + number_text(choice.timestep));
  return timescales_of(all, outer);
}

void choose_step(const Settings& integrator_settings, const TimescaleInputs& all_inputs,
                 const std::vector<std::unique_ptr<ForceTerm>>& terms, DemOptions& options, Facts& facts) {
  const IntegratorParameters integrator = integrator_binding().read(integrator_settings);
  // With multiple time steps the step follows the outer terms' scales alone.
  const TimescaleInputs inputs = integrator.multiple_timestep
                                     ? choose_substep(integrator_settings, integrator, all_inputs, terms, options, facts)
                                     : all_inputs;
  const std::vector<Timescale> scales = model_timescales(inputs);
  const std::optional<double> fixed =
      integrator.timestep_is_auto ? std::nullopt : std::optional<double>(integrator.timestep);
  const TimestepChoice choice = choose_timestep(scales, fixed, integrator.safety);
  if (!fixed && choice.stable_limit && choice.timestep > *choice.stable_limit * (1.0 + 1e-12)) {
    integrator_settings.fail("safety",
                             "safety <= " + number_text(integrator.safety * *choice.stable_limit / choice.timestep) +
                                 " (the auto step " + number_text(choice.timestep) +
                                 " would pass the stability limit " + number_text(*choice.stable_limit) +
                                 " set by the " + choice.stable_limit_scale + ")",
                             number_text(integrator.safety));
  }
  // A step written as the limit itself (e.g. 0.5 tau_v to six digits) is accepted: 1e-6 relative slack.
  if (fixed && choice.stable_limit && *fixed > *choice.stable_limit * (1.0 + 1e-6) && !integrator.allow_unstable) {
    integrator_settings.fail("timestep",
                             "timestep <= " + number_text(*choice.stable_limit) + " (the stability limit set by the " +
                                 choice.stable_limit_scale +
                                 "; use auto, a smaller step, or integrator.allow_unstable: true)",
                             number_text(*fixed));
  }
  const bool adaptive = choice.automatic && integrator.adapt;
  const AdaptiveTimestepSettings adaptive_settings{.ceiling = choice.timestep};
  // The facts list every scale of the model, also those of the inner terms.
  for (auto& fact : step_facts(all_inputs, model_timescales(all_inputs), choice, integrator.safety, adaptive,
                               adaptive_settings)) {
    facts.push_back(std::move(fact));
  }
  options.timestep = choice.timestep;
  if (adaptive) options.adaptive = adaptive_settings;
  options.threads = static_cast<int>(integrator.threads);
  options.neighbour_skin = integrator.neighbour_skin;
  if (!options.stiffness_rule) return;
  // With `stiffness: auto` the same time scales at another k_n give the step and its facts
  // there: the step follows k_n.
  const auto inputs_at = [inputs](double stiffness) { return at_stiffness(inputs, stiffness); };
  options.timestep_for_stiffness = [inputs_at, safety = integrator.safety](double stiffness) {
    return choose_timestep(model_timescales(inputs_at(stiffness)), std::nullopt, safety).timestep;
  };
  options.step_facts_for_stiffness = [inputs_at, all_inputs, safety = integrator.safety, adaptive,
                                      adaptive_settings](double stiffness) {
    const TimescaleInputs all_there = at_stiffness(all_inputs, stiffness);
    return step_facts(all_there, model_timescales(all_there),
                      choose_timestep(model_timescales(inputs_at(stiffness)), std::nullopt, safety), safety, adaptive,
                      adaptive_settings);
  };
}

// `compression`: the box shrinks from the initial state's volume fraction to volume_fraction.
// Returns the box at its end.
Vec3 plan_compression(const Settings& scene, const ParticleSystem& particles, const InitialState& initial,
                      DemOptions& options) {
  if (!scene.has("compression")) return initial.box_size;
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
  // With particles.count the scene check knew the start; a restart's is known only now.
  if (!scene.section("particles").has("count")) {
    const double end_strain = options.compression->end_strain();
    const Settings& run = scene.section("run");
    if (run.has("strain") && run.real("strain") < end_strain) {
      run.fail("strain", "a run at least as long as the compression (to strain " + number_text(end_strain) + ")",
               number_text(run.real("strain")));
    }
    check_observers_start_after(scene, end_strain,
                                "the compression to volume_fraction " + number_text(end) + " ends there");
  }
  return options.compression->end_size();
}

// Periodic pair forces need a box wider than twice the largest reach (no pair through two images).
void check_box_fits(const Settings& scene, const std::vector<std::unique_ptr<ForceTerm>>& terms,
                    const ParticleSystem& particles, const InitialState& initial, const Vec3& final_box_size,
                    double skin, double d_s) {
  std::optional<double> reach;  // the largest gap a pair term acts at
  for (const std::unique_ptr<ForceTerm>& term : terms) {
    if (const std::optional<double> term_reach = term->pair_reach()) reach = std::max(reach.value_or(0.0), *term_reach);
  }
  if (!reach) return;
  const double largest = 2.0 * *std::max_element(particles.radius.begin(), particles.radius.end());
  const double needed = 2.0 * (largest + *reach + skin * d_s);
  if (final_box_size.minCoeff() < needed) {
    initial.box_owner->fail(initial.box_key,
                            "a box at least " + number_text(needed) +
                                " wide (twice the largest diameter plus the pair terms' reach and the neighbour "
                                "skin) for periodic pair forces (use " + initial.box_remedy + ")",
                            "smallest side " + number_text(final_box_size.minCoeff()) +
                                (scene.has("compression") ? " (after the compression)" : ""));
  }
}

}  // namespace

std::unique_ptr<DemModule> make_dem_module(const Settings& scene, const Registry& registry) {
  const double shear_rate = scene.section("flow").real("shear_rate");
  const double viscosity = scene.section("fluid").real("viscosity");

  Facts facts;
  InitialState initial = initial_state(scene, facts);
  const double d_s = smallest_diameter(initial.seeds);
  const double density = particle_density(scene, d_s, shear_rate, viscosity);
  ParticleSystem particles = make_particles(initial.seeds, density);
  facts.emplace_back("density", number_text(density));
  if (shear_rate > 0.0) facts.emplace_back("stokes_number", number_text(density * shear_rate * d_s * d_s / viscosity));

  ForceTermSetup setup{.particles = particles,
                       .fluid_viscosity = viscosity,
                       .shear_rate = shear_rate,
                       .observers_warm_up = earliest_observer_warm_up(scene),
                       .facts = facts};
  std::vector<std::unique_ptr<ForceTerm>> terms = build_force_terms(scene.section("forces"), registry, setup);
  continue_springs(terms, initial, scene.section("particles"), facts);

  TimescaleInputs scales_in;
  scales_in.smallest_mass = *std::min_element(particles.mass.begin(), particles.mass.end());
  scales_in.smallest_diameter = d_s;
  scales_in.shear_rate = shear_rate;
  scales_in.species = sphere_species(particles);
  for (const std::unique_ptr<ForceTerm>& term : terms) term->describe_timescales(scales_in);

  DemOptions options;
  for (const std::unique_ptr<ForceTerm>& term : terms) {
    if (const auto* adjustable = dynamic_cast<const AdjustableStiffness*>(term.get())) {
      if (const std::optional<StiffnessRuleSettings> rule = adjustable->requested_rule()) options.stiffness_rule = rule;
    }
  }
  choose_step(scene.section("integrator"), scales_in, terms, options, facts);
  const Vec3 final_box_size = plan_compression(scene, particles, initial, options);
  options.fluid_viscosity = viscosity;
  options.facts = std::move(facts);
  check_box_fits(scene, terms, particles, initial, final_box_size, options.neighbour_skin, d_s);
  try {
    return std::make_unique<DemModule>(std::move(particles), LeesEdwardsBox(initial.box_size, shear_rate, initial.shear_offset),
                                       std::move(terms), std::move(options));
  } catch (const SimulationError& error) {
    scene.fail("particles", "an initial state within the blow-up bounds", error.what());
  }
}

std::unique_ptr<DemModule> make_dem_module(const Settings& scene) {
  Registry registry;
  register_builtin_force_terms(registry);
  return make_dem_module(scene, registry);
}

}  // namespace thicket::physics
