#include "thicket/physics/dem_module.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "thicket/framework/simulation_error.hpp"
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
  evaluate_forces(/*advance_history=*/false);
  if (adaptive_) {
    // A start that already moves too fast (a restart, given velocities) takes the smaller
    // step from the first step on, instead of failing the check below.
    const double fraction = largest_step_fraction(particles_, box_.flow(), integrator_.timestep(), options_.threads);
    if (adaptive_->update(fraction, clock_)) integrator_.set_timestep(adaptive_->timestep());
  }
  check_state();
}

ForceContext DemModule::force_context() {
  ForceContext context{box_, neighbours_ ? neighbours_->pairs() : std::span<const NeighbourPair>{},
                       integrator_.timestep()};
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

void DemModule::rebuild_neighbours() {
  const ForceContext context = force_context();
  for (const auto& term : terms_) term->release_pairs(context, particles_);
  wrap_into_box(particles_);
  neighbours_->build(particles_.position, particles_.radius, box_);
}

void DemModule::evaluate_forces(bool advance_history) {
  particles_.clear_forces();
  ForceContext context = force_context();
  context.advance_history = advance_history;
  const bool threaded = buffers_.threads() > 1 && context.pairs.size() >= min_pairs_per_parallel_loop;
  if (threaded) buffers_.prepare(particles_.size());
  for (const auto& term : terms_) term->add_forces(context, particles_);
  if (threaded) buffers_.add_into(particles_);
}

double DemModule::check_state() const {
  const BlowUpGuard guard(options_.bounds, clock_);
  const double step_fraction = guard.check_particles(particles_, box_.flow(), integrator_.timestep(), options_.threads);
  for (const auto& term : terms_) term->check_bounds(guard, particles_);
  return step_fraction;
}

void DemModule::step() {
  integrator_.kick(particles_);
  // The half-step velocities are the ones the drift uses, at the positions before it.
  if (neighbours_) {
    neighbours_->add_displacements(particles_.position, particles_.velocity, box_.shear_rate(),
                                   integrator_.timestep());
  }
  integrator_.drift(particles_, box_);
  if (neighbours_) {
    if (neighbours_->needs_rebuild(box_)) rebuild_neighbours();
  } else {
    wrap_into_box(particles_);  // nothing refers to images: keep the positions in the box
  }
  evaluate_forces();
  integrator_.kick(particles_);

  ++clock_.step;
  // From the step count, not summed, so the clock does not drift over millions of steps.
  clock_.time = time_base_ + static_cast<double>(clock_.step - step_base_) * integrator_.timestep();
  clock_.strain = box_.shear_rate() * clock_.time;
  last_step_fraction_ = check_state();
}

std::int64_t DemModule::advance(std::int64_t steps) {
  if (steps < 0) throw std::invalid_argument("DemModule::advance: negative step count");
  for (std::int64_t s = 0; s < steps; ++s) {
    step();
    if (adaptive_ && adaptive_->update(last_step_fraction_, clock_)) {
      integrator_.set_timestep(adaptive_->timestep());
      step_base_ = clock_.step;
      time_base_ = clock_.time;
      return s + 1;
    }
  }
  return steps;
}

std::span<const TimestepChange> DemModule::timestep_changes() const {
  if (!adaptive_) return {};
  return adaptive_->changes();
}

const SnapshotView& DemModule::snapshot(Needs needs) {
  view_ = SnapshotView{};
  view_.clock = clock_;
  view_.provided = needs;
  view_.box = box_.view();
  view_.timestep = integrator_.timestep();
  view_.fluid_viscosity = options_.fluid_viscosity;
  view_.ids = particles_.id;
  view_.radii = particles_.radius;
  view_.species = particles_.species;
  // Observers see the positions in the box (and the velocities that go with them).
  wrapped_positions_ = particles_.position;
  wrapped_velocities_ = particles_.velocity;
  for (std::size_t k = 0; k < particles_.size(); ++k) box_.wrap(wrapped_positions_[k], wrapped_velocities_[k]);
  if (needs.has(Need::positions)) view_.positions = wrapped_positions_;
  if (needs.has(Need::velocities)) {
    view_.velocities = wrapped_velocities_;
    view_.angular_velocities = particles_.angular_velocity;
  }
  // Contacts and stress come from the stored last force evaluation: nothing is recomputed,
  // so a snapshot cannot change the trajectory.
  const ForceContext context = force_context();
  if (needs.has(Need::contacts)) {
    contact_records_.clear();
    for (const auto& term : terms_) term->describe_contacts(particles_, contact_records_);
    for (const auto& term : terms_) term->annotate_contacts(contact_records_);
    // The terms give the image of the neighbour list's frame; observers get the one that
    // joins the wrapped positions (the branch is the same vector).
    for (ContactRecord& record : contact_records_) {
      record.image = box_.minimum_image(wrapped_positions_[record.i], wrapped_positions_[record.j]).image;
    }
    view_.contacts = contact_records_;
  }
  if (needs.has(Need::stress)) {
    stress_ = StressParts{};
    for (const auto& term : terms_) term->add_stress(context, particles_, stress_);
    if (fluid_viscosity_) add_fluid_stress(particles_, box_, *fluid_viscosity_, stress_);
    stress_.kinetic = kinetic_stress(particles_, box_);
    view_.stress = &stress_;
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
}

std::vector<std::pair<std::string, std::string>> DemModule::facts() const {
  std::vector<std::pair<std::string, std::string>> facts = options_.facts;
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
  facts.emplace_back("threads", std::to_string(buffers_.threads()) +
                                    " (OpenMP; bitwise reproducible for a fixed thread count)");
  return facts;
}

}  // namespace thicket::physics
