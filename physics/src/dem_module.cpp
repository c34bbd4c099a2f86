#include "thicket/physics/dem_module.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "thicket/framework/simulation_error.hpp"
#include "thicket/framework/vector_datasets.hpp"
#include "thicket/physics/final_state.hpp"
#include "thicket/physics/fluid_stress.hpp"

namespace thicket::physics {

Mat3 kinetic_stress(const ParticleSystem& particles, const LeesEdwardsBox& box) {
  const SimpleShearFlow flow = box.flow();
  Mat3 sum = Mat3::Zero();
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Vec3 peculiar = particles.velocity[k] - flow.velocity_at(particles.position[k]);
    sum += particles.mass[k] * peculiar * peculiar.transpose();
  }
  return -sum / box.volume();
}

DemModule::DemModule(ParticleSystem particles, LeesEdwardsBox box, std::vector<std::unique_ptr<ForceTerm>> terms,
                     DemOptions options)
    : particles_(std::move(particles)),
      box_(std::move(box)),
      terms_(std::move(terms)),
      buffers_(options.threads),
      integrator_(options.timestep, options.threads),
      options_(std::move(options)) {
  if (options_.adaptive) {
    if (options_.adaptive->ceiling != options_.timestep) {
      throw std::invalid_argument("DemModule: the adaptive step's ceiling must be the initial time step");
    }
    adaptive_.emplace(*options_.adaptive);
  }
  for (const double a : particles_.radius) solid_volume_ += (4.0 / 3.0) * std::numbers::pi * a * a * a;
  for (const auto& term : terms_) {
    if (auto* adjustable = dynamic_cast<AdjustableStiffness*>(term.get())) adjustable_ = adjustable;
  }
  if (options_.stiffness_rule) {
    if (!adjustable_ || !options_.timestep_for_stiffness || particles_.radius.empty()) {
      throw std::invalid_argument("DemModule: a stiffness rule needs particles, a contact term and the step for a k_n");
    }
    const double smallest_diameter = 2.0 * *std::min_element(particles_.radius.begin(), particles_.radius.end());
    stiffness_rule_.emplace(*options_.stiffness_rule, smallest_diameter);
    if (adjustable_->stiffness() != stiffness_rule_->stiffness()) {
      throw std::invalid_argument("DemModule: the contact term must start at the rule's initial stiffness");
    }
  }
  if (options_.compression && (options_.compression->size_at(0.0) - box_.size()).norm() > 1e-12 * box_.size().norm()) {
    throw std::invalid_argument("DemModule: the compression must start from the box it is given");
  }
  if (options_.multiple_timestep) {
    const MultipleTimestepOptions& multiple = *options_.multiple_timestep;
    const auto named = [](const std::vector<std::string>& names, std::string_view name) {
      return std::find(names.begin(), names.end(), name) != names.end();
    };
    for (const auto* names : {&multiple.inner_terms, &multiple.split_terms}) {
      for (const std::string& name : *names) {
        if (std::none_of(terms_.begin(), terms_.end(), [&name](const auto& term) { return term->name() == name; })) {
          throw std::invalid_argument("DemModule: '" + name + "' is not a force term of the module");
        }
      }
    }
    // The inner term that owns contacts carries the split terms' touching pairs in its own
    // loop where they can ride along (one pass over the pairs per substep, not two).
    std::size_t carrier = terms_.size();
    for (std::size_t t = 0; t < terms_.size(); ++t) {
      if (named(multiple.inner_terms, terms_[t]->name()) && terms_[t]->carries_riders()) carrier = t;
    }
    std::vector<TermCall> touching_calls;
    for (std::size_t t = 0; t < terms_.size(); ++t) {
      ForceTerm* term = terms_[t].get();
      if (named(multiple.inner_terms, term->name())) {
        inner_terms_.push_back({term, PairPart::all});
      } else if (named(multiple.split_terms, term->name())) {
        if (!term->splits_at_contact()) {
          throw std::invalid_argument("DemModule: the term '" + std::string(term->name()) +
                                      "' cannot evaluate its touching pairs apart");
        }
        if (carrier < terms_.size() && term->touching_rider()) {
          riders_.push_back(term->touching_rider());
          rider_names_.emplace_back(term->name());
        } else {
          touching_calls.push_back({term, PairPart::touching});
        }
        outer_terms_.push_back({term, PairPart::apart});
      } else {
        outer_terms_.push_back({term, PairPart::all});
      }
    }
    for (TermCall& call : inner_terms_) call.with_riders = !riders_.empty() && call.term == terms_[carrier].get();
    inner_terms_.insert(inner_terms_.end(), touching_calls.begin(), touching_calls.end());
    if (outer_terms_.empty()) throw std::invalid_argument("DemModule: multiple time steps need a term on the outer step");
    if (!(multiple.substep_limit > 0.0)) throw std::invalid_argument("DemModule: the substep limit must be positive");
    substep_limit_ = multiple.substep_limit;
    substep_integrator_.emplace(options_.timestep, options_.threads);
    outer_force_.assign(particles_.size(), Vec3::Zero());
    outer_torque_.assign(particles_.size(), Vec3::Zero());
    set_timestep(options_.timestep);
  } else {
    for (const auto& term : terms_) inner_terms_.push_back({term.get(), PairPart::all});
  }
  wrap_into_box(particles_);
  // The one place that decides whether a fluid is modelled: any hydrodynamic term says so.
  for (const auto& term : terms_) {
    const std::optional<double> viscosity = term->suspending_fluid_viscosity();
    if (!viscosity) continue;
    if (fluid_viscosity_ && *fluid_viscosity_ != *viscosity) {
      throw std::invalid_argument("DemModule: the hydrodynamic terms disagree on the fluid viscosity");
    }
    fluid_viscosity_ = viscosity;
  }
  model_.shear_rate = box_.shear_rate();
  model_.fluid_viscosity = options_.fluid_viscosity;
  model_.hydrodynamic = fluid_viscosity_.has_value();
  for (const auto& term : terms_) {
    model_.force_terms.emplace_back(term->name());
    const std::optional<FrictionLaw> law = term->friction_law();
    if (!law) continue;
    if (model_.friction) throw std::invalid_argument("DemModule: two terms give the contacts a friction law");
    model_.friction = law;
  }
  std::optional<double> reach;
  for (const auto& term : terms_) {
    if (const auto term_reach = term->pair_reach()) reach = std::max(reach.value_or(0.0), *term_reach);
  }
  if (reach && !particles_.radius.empty()) {
    const double smallest_diameter = 2.0 * *std::min_element(particles_.radius.begin(), particles_.radius.end());
    neighbours_.emplace(*reach, options_.neighbour_skin * smallest_diameter, options_.threads);
    neighbours_->build(particles_.position, particles_.radius, box_);
  }
  // Forces for the first half kick: no step has been taken, so no history is advanced.
  evaluate_all_forces(/*advance_history=*/false);
  if (adaptive_) {
    // A start that already moves too fast (a restart, given velocities) takes the smaller
    // step from the first step on, instead of failing the check below.
    const double fraction = largest_step_fraction(particles_, box_.flow(), integrator_.timestep(), options_.threads);
    if (adaptive_->update(fraction, clock_)) set_timestep(adaptive_->timestep());
  }
  check_state();
}

ForceContext DemModule::force_context(double dt) {
  ForceContext context{box_, neighbours_ ? neighbours_->pairs() : std::span<const NeighbourPair>{}, dt};
  if (neighbours_) {
    context.frame = neighbours_->frame(box_);
    context.pair_generation = neighbours_->builds();
  }
  context.buffers = &buffers_;
  return context;
}

void DemModule::wrap_into_box(ParticleSystem& particles) const {
  for (std::size_t k = 0; k < particles.size(); ++k) box_.wrap(particles.position[k], particles.velocity[k]);
}

void DemModule::set_timestep(double timestep) {
  integrator_.set_timestep(timestep);
  if (!substep_integrator_) return;
  // The fewest equal substeps no longer than the limit (1e-12: a step equal to a multiple of
  // the limit, up to round-off, takes that multiple).
  substeps_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(timestep / substep_limit_ * (1.0 - 1e-12))));
  substep_integrator_->set_timestep(timestep / static_cast<double>(substeps_));
}

void DemModule::rebuild_neighbours() {
  const ForceContext context = force_context(substep_integrator_ ? substep_integrator_->timestep() : integrator_.timestep());
  for (const auto& term : terms_) term->release_pairs(context, particles_);
  wrap_into_box(particles_);
  neighbours_->build(particles_.position, particles_.radius, box_);
}

void DemModule::evaluate_forces(std::span<const TermCall> calls, double dt, bool advance_history,
                                bool keep_records) {
  particles_.clear_forces();
  ForceContext context = force_context(dt);
  context.advance_history = advance_history;
  context.keep_records = keep_records;
  const bool threaded = buffers_.threads() > 1 && context.pairs.size() >= min_pairs_per_parallel_loop;
  if (threaded) buffers_.prepare(particles_.size());
  for (const TermCall& call : calls) {
    context.part = call.part;
    context.riders = call.with_riders ? std::span<TouchingPairRider* const>(riders_) : std::span<TouchingPairRider* const>{};
    call.term->add_forces(context, particles_);
  }
  if (threaded) buffers_.add_into(particles_);
  // A term solving for its forces needs every other term's first (the implicit squeeze).
  context.riders = {};
  for (const TermCall& call : calls) {
    if (!call.term->has_implicit_forces()) continue;
    context.part = call.part;
    call.term->add_implicit_forces(context, particles_);
  }
}

void DemModule::evaluate_outer_forces(bool advance_history) {
  // The particles' arrays keep the inner terms' forces (the substeps' kicks use them); the
  // outer terms' go to their own arrays, swapped in for the evaluation.
  std::swap(particles_.force, outer_force_);
  std::swap(particles_.torque, outer_torque_);
  evaluate_forces(outer_terms_, integrator_.timestep(), advance_history);
  std::swap(particles_.force, outer_force_);
  std::swap(particles_.torque, outer_torque_);
}

void DemModule::evaluate_all_forces(bool advance_history) {
  if (substep_integrator_) {
    evaluate_outer_forces(advance_history);
    evaluate_forces(inner_terms_, substep_integrator_->timestep(), advance_history);
  } else {
    evaluate_forces(inner_terms_, integrator_.timestep(), advance_history);
  }
}

double DemModule::check_state() const {
  return check_state(largest_step_fraction(particles_, box_.flow(), integrator_.timestep(), options_.threads));
}

double DemModule::check_state(double largest_fraction) const {
  const BlowUpGuard guard(options_.bounds, clock_);
  const double step_fraction =
      guard.check_measured_particles(particles_, box_.flow(), integrator_.timestep(), largest_fraction);
  for (const auto& term : terms_) term->check_bounds(guard, particles_);
  return step_fraction;
}

void DemModule::compress_to(double strain) {
  const double side = options_.compression->size_at(strain).x();
  const double factor = side / box_.size().x();
  if (factor == 1.0) return;
  // x -> S x about the origin, as the box and its images; u_inf = gdot y x_hat then changes by
  // gdot (S - 1) y at each particle, and v moves with it, so v - u_inf(x) is unchanged.
  const double gdot = box_.shear_rate();
  for (std::size_t k = 0; k < particles_.size(); ++k) {
    Vec3& x = particles_.position[k];
    particles_.velocity[k].x() += gdot * (factor - 1.0) * x.y();
    x *= factor;
  }
  box_.scale(factor);
  if (neighbours_) neighbours_->scale(factor);
}

void DemModule::kick_and_drift(const VelocityVerlet& integrator) {
  // Kick, the list's displacements and drift in one pass over the particles (one read of
  // each array instead of three: docs/benchmarks.md, "Fewer passes"). The half-step
  // velocities are the ones the drift uses, at the positions before it.
  if (neighbours_) {
    Vec3* displacement = neighbours_->displacements();
    const Vec3* position = particles_.position.data();
    const Vec3* velocity = particles_.velocity.data();
    const double gdot = box_.shear_rate();
    const double dt = integrator.timestep();
    neighbours_->record_largest(integrator.kick_and_drift(particles_, box_, [=](std::size_t k) {
      return NeighbourList::displace(displacement[k], position[k], velocity[k], gdot, dt);
    }));
  } else {
    integrator.kick(particles_);
    integrator.drift(particles_, box_);
  }
}

double DemModule::last_kick(std::span<const Vec3> forces, std::span<const Vec3> torques) {
  // The step's last kick and the blow-up guard's measure of the motion (largest_step_fraction)
  // in one pass over the particles instead of two: the same kick, the same measure of the
  // same values, bitwise.
  const Vec3* position = particles_.position.data();
  const Vec3* velocity = particles_.velocity.data();
  const Vec3* angular_velocity = particles_.angular_velocity.data();
  const double* radius = particles_.radius.data();
  const double gdot = box_.flow().shear_rate;
  const double dt = integrator_.timestep();
  const double dt_sq = dt * dt;
  return std::sqrt(integrator_.kick_and_measure(particles_, forces, torques, [=](std::size_t k) {
    return step_fraction_sq_or_nan(position[k], velocity[k], angular_velocity[k], radius[k], gdot, dt_sq);
  }));
}

void DemModule::settle_positions(double time) {
  if (options_.compression) compress_to(box_.shear_rate() * time);
  if (neighbours_) {
    if (neighbours_->needs_rebuild(box_)) rebuild_neighbours();
  } else {
    wrap_into_box(particles_);  // nothing refers to images: keep the positions in the box
  }
}

void DemModule::step() {
  const double dt = integrator_.timestep();
  double largest_fraction = 0.0;
  if (!substep_integrator_) {
    kick_and_drift(integrator_);
    settle_positions(time_base_ + static_cast<double>(clock_.step + 1 - step_base_) * dt);
    evaluate_forces(inner_terms_, dt);
    largest_fraction = last_kick(particles_.force, particles_.torque);
  } else {
    // r-RESPA (the impulse form of Tuckerman, Berne & Martyna 1992): half a kick of the
    // outer terms' forces, the inner terms' velocity-Verlet substeps, the outer terms' forces
    // at the new positions (with the velocities after the last substep, as the single step
    // has the half-step ones), and their second half kick.
    integrator_.kick(particles_, outer_force_, outer_torque_);
    const double step_start = time_base_ + static_cast<double>(clock_.step - step_base_) * dt;
    const VelocityVerlet& substep = *substep_integrator_;
    for (std::int64_t k = 1; k <= substeps_; ++k) {
      kick_and_drift(substep);
      settle_positions(step_start + static_cast<double>(k) * substep.timestep());
      evaluate_forces(inner_terms_, substep.timestep(), /*advance_history=*/true, /*keep_records=*/k == substeps_);
      substep.kick(particles_);
    }
    evaluate_outer_forces();
    largest_fraction = last_kick(outer_force_, outer_torque_);
  }

  ++clock_.step;
  // From the step count, not summed, so the clock does not drift over millions of steps.
  clock_.time = time_base_ + static_cast<double>(clock_.step - step_base_) * integrator_.timestep();
  clock_.strain = box_.shear_rate() * clock_.time;
  last_step_fraction_ = check_state(largest_fraction);
}

bool DemModule::update_stiffness() {
  if (!stiffness_rule_ || stiffness_rule_->settled()) return false;
  const double step_strain = box_.shear_rate() * integrator_.timestep();
  const std::optional<double> stiffness =
      stiffness_rule_->update(adjustable_->overlap_sample(particles_), clock_, step_strain);
  if (stiffness) follow_stiffness(*stiffness);
  if (stiffness_rule_->settled()) stop_if_stiffness_off_target();
  return stiffness.has_value();
}

void DemModule::follow_stiffness(double stiffness) {
  adjustable_->set_stiffness(stiffness);
  // The substep follows k_n (when the stiff term is an inner one).
  if (substep_integrator_ && options_.multiple_timestep->substep_limit_for_stiffness) {
    substep_limit_ = options_.multiple_timestep->substep_limit_for_stiffness(stiffness);
  }
  // The step follows k_n: a new ceiling for the adaptive step, or the new auto step itself.
  const double ceiling = options_.timestep_for_stiffness(stiffness);
  timestep_after_stiffness_change_.push_back(ceiling);
  if (adaptive_) {
    adaptive_->set_ceiling(ceiling);
  } else {
    set_timestep(ceiling);
  }
  // The substeps of a step whose size the change left (advance() sets the adaptive one's).
  set_timestep(integrator_.timestep());
}

void DemModule::stop_if_stiffness_off_target() const {
  if (!stiffness_rule_->settings().stop_off_target) return;
  const std::optional<std::string> off_target = stiffness_rule_->off_target_at_end();
  if (!off_target) return;
  std::ostringstream why;
  why << "the contact stiffness rule ended its warm-up at step " << clock_.step << " (strain " << clock_.strain
      << ") off its target: " << *off_target
      << "; what the run would average is not the hard-sphere state the scene asks for, so it ends here "
         "(forces.contact.auto_stiffness.off_target: stop; set it to continue to average it all the same)";
  throw RunStoppedByScene(why.str());
}

std::int64_t DemModule::advance(std::int64_t steps) {
  if (steps < 0) throw std::invalid_argument("DemModule::advance: negative step count");
  for (std::int64_t s = 0; s < steps; ++s) {
    step();
    const double before = integrator_.timestep();
    const bool stiffness_changed = update_stiffness();
    const bool adapted = adaptive_ && adaptive_->update(last_step_fraction_, clock_);
    if (adaptive_ && (stiffness_changed || adapted)) set_timestep(adaptive_->timestep());
    if (integrator_.timestep() != before) {
      step_base_ = clock_.step;
      time_base_ = clock_.time;
      return s + 1;
    }
  }
  return steps;
}

double DemModule::volume_fraction() const { return solid_volume_ / box_.volume(); }

std::span<const TimestepChange> DemModule::timestep_changes() const {
  if (!adaptive_) return {};
  return adaptive_->changes();
}

const SnapshotView& DemModule::snapshot(Needs needs) {
  view_ = SnapshotView{};
  view_.clock = clock_;
  view_.box = box_.view();
  view_.timestep = integrator_.timestep();
  view_.set_model(model_);
  view_.set_particles(particles_.id, particles_.radius, particles_.species);
  // Observers see the positions in the box (and the velocities that go with them).
  wrapped_positions_ = particles_.position;
  wrapped_velocities_ = particles_.velocity;
  for (std::size_t k = 0; k < particles_.size(); ++k) box_.wrap(wrapped_positions_[k], wrapped_velocities_[k]);
  if (needs.has(Need::positions)) view_.set_positions(wrapped_positions_);
  if (needs.has(Need::velocities)) view_.set_velocities(wrapped_velocities_, particles_.angular_velocity);
  // Contacts and stress come from the stored last force evaluation: nothing is recomputed,
  // so a snapshot cannot change the trajectory.
  const ForceContext context = force_context(integrator_.timestep());
  if (needs.has(Need::contacts)) {
    contact_records_.clear();
    for (const auto& term : terms_) term->describe_contacts(particles_, contact_records_);
    for (const auto& term : terms_) term->annotate_contacts(contact_records_);
    // The terms give the image of the neighbour list's frame; observers get the one that
    // joins the wrapped positions (the branch is the same vector).
    for (ContactRecord& record : contact_records_) {
      record.image = box_.minimum_image(wrapped_positions_[record.i], wrapped_positions_[record.j]).image;
    }
    view_.set_contacts(contact_records_);
  }
  if (needs.has(Need::near_contacts)) {
    near_records_.clear();
    for (const auto& term : terms_) term->describe_near_contacts(particles_, near_records_);
    for (ContactRecord& record : near_records_) {
      record.image = box_.minimum_image(wrapped_positions_[record.i], wrapped_positions_[record.j]).image;
    }
    view_.set_near_contacts(near_records_);
  }
  if (needs.has(Need::stress)) {
    stress_ = StressParts{};
    for (const auto& term : terms_) term->add_stress(context, particles_, stress_);
    if (fluid_viscosity_) add_fluid_stress(particles_, box_, *fluid_viscosity_, stress_);
    stress_.kinetic = kinetic_stress(particles_, box_);
    view_.set_stress(stress_);
  }
  return view_;
}

ParticleSystem DemModule::wrapped_particles() const {
  ParticleSystem wrapped = particles_;
  wrap_into_box(wrapped);
  return wrapped;
}

void DemModule::write_state(Sink& group) const {
  std::vector<TangentialSpring> springs;
  for (const auto& term : terms_) {
    const std::vector<TangentialSpring> held = term->tangential_springs(particles_);
    springs.insert(springs.end(), held.begin(), held.end());
  }
  write_final_state(group, wrapped_particles(), box_, clock_, springs);
  if (adaptive_) write_timestep_changes(group.group("timestep_changes"), adaptive_->changes());
  if (stiffness_rule_) {
    Sink& stiffness = group.group("stiffness");
    write_stiffness_history(stiffness, *stiffness_rule_);
    if (!timestep_after_stiffness_change_.empty()) {
      stiffness.write("timestep", std::span<const double>(timestep_after_stiffness_change_),
                      {timestep_after_stiffness_change_.size()});
    }
  }
}

std::string DemModule::not_resumable_because() const {
  for (const auto& term : terms_) {
    if (!term->resumable()) {
      return "the force term '" + std::string(term->name()) + "' keeps no checkpoints (ForceTerm::resumable)";
    }
  }
  return {};
}

std::vector<std::pair<std::string, double>> DemModule::figures() const {
  std::vector<std::pair<std::string, double>> figures;
  if (adjustable_) figures.emplace_back("contact_stiffness", adjustable_->stiffness());
  if (substep_integrator_) figures.emplace_back("substeps", static_cast<double>(substeps_));
  for (const auto& term : terms_) {
    for (auto& figure : term->figures()) figures.push_back(std::move(figure));
  }
  if (stiffness_rule_) {
    figures.emplace_back("contact_stiffness_jammed", stiffness_rule_->jammed() ? 1.0 : 0.0);
    if (const auto exponent = stiffness_rule_->response_exponent()) {
      figures.emplace_back("contact_stiffness_response", *exponent);
    }
  }
  return figures;
}

std::vector<std::pair<std::string, std::string>> DemModule::facts() const {
  std::vector<std::pair<std::string, std::string>> facts = options_.facts;
  if (stiffness_rule_ && adjustable_ && options_.step_facts_for_stiffness) {
    // The step's facts at the k_n the rule holds now (the ones built with the scene are those of
    // the initial k_n, which the run left behind).
    for (auto& fact : options_.step_facts_for_stiffness(adjustable_->stiffness())) {
      const std::string& key = fact.first;
      const auto same = std::find_if(facts.begin(), facts.end(), [&key](const auto& old) { return old.first == key; });
      if (same != facts.end()) {
        same->second = std::move(fact.second);
      } else {
        facts.push_back(std::move(fact));
      }
    }
  }
  std::ostringstream fraction;
  fraction << volume_fraction();
  facts.emplace_back("volume_fraction", fraction.str());
  if (stiffness_rule_) facts.emplace_back("contact_stiffness_rule", stiffness_rule_->explanation());
  if (options_.compression) {
    const ShearCompression& compression = *options_.compression;
    std::ostringstream text;
    text << "under shear from volume fraction " << compression.start_fraction() << " at " << compression.rate()
         << " per strain to " << compression.end_fraction() << ", reached at strain " << compression.end_strain()
         << (clock_.strain >= compression.end_strain() ? "" : " (not yet)") << "; now " << volume_fraction();
    facts.emplace_back("compression", text.str());
  }
  std::ostringstream terms;
  for (std::size_t t = 0; t < terms_.size(); ++t) terms << (t ? ", " : "") << terms_[t]->name();
  facts.emplace_back("force_terms", terms_.empty() ? "none" : terms.str());
  facts.emplace_back("fluid_stress", fluid_viscosity_ ? "isolated-particle stresslet 5 phi eta_f E_inf and solvent "
                                                        "2 eta_f E_inf (a hydrodynamic term is present)"
                                                      : "none (no drag or lubrication: a dry scene)");
  std::ostringstream box;
  box << box_.size().x() << " x " << box_.size().y() << " x " << box_.size().z()
      << " (Lees-Edwards offset " << box_.offset() << ")";
  facts.emplace_back("box", box.str());
  if (neighbours_) {
    std::ostringstream list;
    list << "Verlet list, skin " << neighbours_->skin() << ", built " << neighbours_->builds() << " times so far";
    facts.emplace_back("neighbour_list", list.str());
  } else {
    facts.emplace_back("neighbour_list", "none (no pair term)");
  }
  if (adaptive_) {
    const auto& changes = adaptive_->changes();
    std::ostringstream adapted;
    adapted << changes.size() << " changes";
    if (!changes.empty()) {
      const auto smallest = std::min_element(changes.begin(), changes.end(),
                                             [](const TimestepChange& a, const TimestepChange& b) { return a.to < b.to; });
      adapted << " (smallest " << smallest->to << " from step " << smallest->clock.step << "; now "
              << integrator_.timestep() << ")";
    }
    facts.emplace_back("timestep_changes", adapted.str());
  }
  if (substep_integrator_) {
    const auto names = [this](const std::vector<TermCall>& group) {
      std::string text;
      for (const TermCall& call : group) {
        text += (text.empty() ? "" : ", ") + std::string(call.term->name()) +
                (call.part == PairPart::touching ? " (touching pairs)"
                 : call.part == PairPart::apart  ? " (pairs apart)"
                                                 : "");
        // The riders' touching pairs are added in this term's own pair loop.
        if (call.with_riders) {
          for (const std::string& rider : rider_names_) text += ", " + rider + " (touching pairs)";
        }
      }
      return text;
    };
    std::ostringstream multiple;
    multiple << "r-RESPA (Tuckerman, Berne & Martyna 1992): " << names(inner_terms_) << " on " << substeps_
             << " substeps of " << substep_integrator_->timestep() << " (at most " << substep_limit_
             << ") per step of " << integrator_.timestep() << "; " << names(outer_terms_) << " once per step";
    facts.emplace_back("multiple_timestep", multiple.str());
  }
  facts.emplace_back("threads", std::to_string(buffers_.threads()) +
                                    " (OpenMP; bitwise reproducible for a fixed thread count)");
  return facts;
}

void DemModule::write_checkpoint(Sink& state) const {
  Sink& particles = state.group("particles");
  const std::size_t n = particles_.size();
  const std::vector<std::int64_t> ids(particles_.id.begin(), particles_.id.end());
  const std::vector<std::int64_t> species(particles_.species.begin(), particles_.species.end());
  particles.write("id", std::span<const std::int64_t>(ids), {n});
  particles.write("species", std::span<const std::int64_t>(species), {n});
  particles.write("radius", std::span<const double>(particles_.radius), {n});
  particles.write("mass", std::span<const double>(particles_.mass), {n});
  particles.write("inertia", std::span<const double>(particles_.inertia), {n});
  write_vectors(particles, "position", particles_.position);
  write_vectors(particles, "velocity", particles_.velocity);
  write_vectors(particles, "angular_velocity", particles_.angular_velocity);
  write_vectors(particles, "force", particles_.force);
  write_vectors(particles, "torque", particles_.torque);
  box_.write_checkpoint(state.group("box"));
  if (neighbours_) neighbours_->write_checkpoint(state.group("neighbours"));
  Sink& terms = state.group("terms");
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    terms_[t]->write_checkpoint(terms.group(std::to_string(t) + "_" + std::string(terms_[t]->name())), particles_);
  }
  Sink& clock = state.group("clock");
  write_clock(clock, clock_);
  write_value(clock, "step_base", step_base_);
  write_value(clock, "time_base", time_base_);
  write_value(state, "timestep", integrator_.timestep());
  if (substep_integrator_) {
    write_value(state, "substep_limit", substep_limit_);
    write_vectors(state, "outer_force", outer_force_);
    write_vectors(state, "outer_torque", outer_torque_);
  }
  write_value(state, "last_step_fraction", last_step_fraction_);
  write_value(state, "solid_volume", solid_volume_);
  if (adaptive_) adaptive_->write_checkpoint(state.group("adaptive_timestep"));
  if (stiffness_rule_) stiffness_rule_->write_checkpoint(state.group("stiffness_rule"));
  state.write("timestep_after_stiffness_change", std::span<const double>(timestep_after_stiffness_change_),
              {timestep_after_stiffness_change_.size()});
}

void DemModule::read_checkpoint(const StateReader& state) {
  const StateReader particles = state.group("particles");
  const std::vector<std::int64_t> ids = particles.integers("id");
  const std::size_t n = ids.size();
  if (n != particles_.size()) {
    throw std::runtime_error(state.path() + ": the checkpoint holds " + std::to_string(n) + " particles, the scene " +
                             std::to_string(particles_.size()));
  }
  ParticleSystem restored;
  restored.id.assign(ids.begin(), ids.end());
  for (const std::int64_t species : particles.integers("species")) restored.species.push_back(static_cast<std::uint8_t>(species));
  restored.radius = particles.reals("radius");
  restored.mass = particles.reals("mass");
  restored.inertia = particles.reals("inertia");
  restored.position = particles.vectors("position");
  restored.velocity = particles.vectors("velocity");
  restored.angular_velocity = particles.vectors("angular_velocity");
  restored.force = particles.vectors("force");
  restored.torque = particles.vectors("torque");
  for (const std::size_t size : {restored.species.size(), restored.radius.size(), restored.mass.size(),
                                 restored.inertia.size(), restored.position.size(), restored.velocity.size(),
                                 restored.angular_velocity.size(), restored.force.size(), restored.torque.size()}) {
    if (size != n) throw std::runtime_error(state.path() + "/particles: the arrays disagree on the number of particles");
  }
  particles_ = std::move(restored);
  box_.read_checkpoint(state.group("box"));
  if (neighbours_) neighbours_->read_checkpoint(state.group("neighbours"));
  const StateReader terms = state.group("terms");
  for (std::size_t t = 0; t < terms_.size(); ++t) {
    const std::string name = std::to_string(t) + "_" + std::string(terms_[t]->name());
    if (!terms.has(name)) throw std::runtime_error(terms.path() + ": has no state of force term " + name);
    terms_[t]->read_checkpoint(terms.group(name));
  }
  const StateReader clock = state.group("clock");
  clock_ = clock.clock();
  step_base_ = clock.integer("step_base");
  time_base_ = clock.real("time_base");
  if (substep_integrator_) {
    substep_limit_ = state.real("substep_limit");
    outer_force_ = state.vectors("outer_force");
    outer_torque_ = state.vectors("outer_torque");
    if (outer_force_.size() != n || outer_torque_.size() != n) {
      throw std::runtime_error(state.path() + ": the outer forces disagree on the number of particles");
    }
  }
  set_timestep(state.real("timestep"));
  last_step_fraction_ = state.real("last_step_fraction");
  solid_volume_ = state.real("solid_volume");
  if (adaptive_) adaptive_->read_checkpoint(state.group("adaptive_timestep"));
  if (stiffness_rule_) stiffness_rule_->read_checkpoint(state.group("stiffness_rule"));
  timestep_after_stiffness_change_ = state.reals("timestep_after_stiffness_change");
}

}  // namespace thicket::physics
