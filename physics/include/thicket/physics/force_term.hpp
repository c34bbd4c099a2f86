#pragma once
#include "thicket/framework/sink.hpp"
#include "thicket/framework/state_reader.hpp"
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "thicket/framework/friction_law.hpp"
#include "thicket/framework/snapshot.hpp"
#include "thicket/physics/blow_up_guard.hpp"
#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/neighbour_list.hpp"
#include "thicket/physics/particle_system.hpp"
#include "thicket/physics/tangential_spring.hpp"
#include "thicket/physics/timestep_rule.hpp"

namespace thicket::physics {

class PairForceBuffers;

// Which part of its pair forces a pair term evaluates. Multiple time steps can put the stiff
// part of a term's touching pairs (the lubrication's normal resistance in overlap: the
// contacts' dashpot) on the inner step with the contacts, and the rest on the outer step
// (ForceTerm::splits_at_contact).
enum class PairPart {
  all,
  touching,  // the stiff part of the touching pairs (|r| < a_i + a_j, as ContactForce decides it)
  apart,     // the rest: the pairs apart, and the touching pairs' other parts
};

class TouchingPairRider;

// What a force term sees when it evaluates: the box (offset at the current time) and, when
// any pair term is present, the neighbour pairs (empty otherwise).
struct ForceContext {
  const LeesEdwardsBox& box;
  std::span<const NeighbourPair> pairs;
  double timestep = 0.0;
  // False only for the module's initial evaluation, which gives the first half kick its forces
  // before any step is taken: per-pair history (the tangential springs) is used but not
  // advanced by a step (as LAMMPS does at setup), so a restarted run continues its springs
  // exactly instead of adding one step of slip.
  bool advance_history = true;
  // What the pairs' images refer to (the neighbour list's frame); unset: the positions are
  // wrapped into the box at its current offset (a hand-made pair list).
  std::optional<PairFrame> frame;
  // Counts the neighbour-list builds: per-pair state indexed like `pairs` is valid only for
  // the generation it was made in.
  std::int64_t pair_generation = 0;
  // The per-thread force accumulators of a pair loop on several threads; null: one thread.
  PairForceBuffers* buffers = nullptr;
  // Anything but `all` only for a term that splits_at_contact().
  PairPart part = PairPart::all;
  // For the term that owns contacts (carries_riders): terms that add their share to each
  // touching pair it finds, in its own loop (they are then not evaluated on their own).
  std::span<TouchingPairRider* const> riders;
  // False on the substeps before a step's last: a rider need not keep its pairs' records (the
  // stress and the snapshots describe the state at the end of the step).
  bool keep_records = true;

  [[nodiscard]] PairFrame pair_frame() const { return frame ? *frame : PairFrame::wrapped(box); }
};

// One interaction of the model (contact, drag, lubrication, or a plugin's), built only when the
// scene names it (force_term_registry.hpp). The module sums the terms in the registry's order:
// the built-ins contact, drag, lubrication, then the plugins' terms.
class ForceTerm {
 public:
  virtual ~ForceTerm() = default;
  ForceTerm() = default;
  ForceTerm(const ForceTerm&) = delete;
  ForceTerm& operator=(const ForceTerm&) = delete;

  [[nodiscard]] virtual std::string_view name() const = 0;
  // For a pair term, the largest surface gap h = |r| - a_i - a_j at which it acts (0 when it
  // acts only on overlapping pairs); nullopt for a one-body term, which needs no neighbours.
  [[nodiscard]] virtual std::optional<double> pair_reach() const = 0;
  // Adds the term's forces and torques at the current positions and (half-step) velocities.
  // Called once per step; the only place a term may update its own per-pair state.
  virtual void add_forces(const ForceContext& context, ParticleSystem& particles) = 0;
  // Adds the term's part of the stress for the state of the last add_forces; changes nothing.
  virtual void add_stress(const ForceContext& context, const ParticleSystem& particles,
                          StressParts& stress) const = 0;
  // The neighbour list is about to be rebuilt (and the particles reordered): a term with
  // per-pair state indexed like context.pairs keys it by particle ids now, and finds it again
  // for the new pairs at its next add_forces. `context` and `particles` are as of the last
  // add_forces.
  virtual void release_pairs(const ForceContext& context, const ParticleSystem& particles) {
    (void)context;
    (void)particles;
  }
  // A term some of whose forces depend on the velocities they produce and are solved for (the
  // lubrication's implicit squeeze): after every term's add_forces, with the others' forces
  // summed in particles.force, add_implicit_forces adds its own. Not with multiple time steps.
  [[nodiscard]] virtual bool has_implicit_forces() const { return false; }
  virtual void add_implicit_forces(const ForceContext& context, ParticleSystem& particles) {
    (void)context;
    (void)particles;
  }
  // Appends the contact records of the last add_forces (the term that owns contacts); changes nothing.
  virtual void describe_contacts(const ParticleSystem& particles, std::vector<ContactRecord>& contacts) const {
    (void)particles;
    (void)contacts;
  }
  // Appends the records of the pairs not touching inside the term's regularised gap
  // (0 <= h < h_min: the lubrication term); changes nothing.
  virtual void describe_near_contacts(const ParticleSystem& particles, std::vector<ContactRecord>& near) const {
    (void)particles;
    (void)near;
  }
  // Adds this term's share to the records the terms appended (e.g. the lubrication part of the
  // normal force). Called after every term's describe_contacts, so the order of the terms does
  // not matter; changes nothing.
  virtual void annotate_contacts(std::vector<ContactRecord>& contacts) const { (void)contacts; }
  // The viscosity of the suspending fluid for a hydrodynamic term (drag, lubrication), nullopt
  // for a dry one. A scene with any hydrodynamic term gets the fluid's stress (the
  // isolated-particle stresslet and the solvent) once, from the module (fluid_stress.hpp).
  [[nodiscard]] virtual std::optional<double> suspending_fluid_viscosity() const { return std::nullopt; }
  // The Coulomb law that bounds the tangential force of the contacts this term describes (the
  // term that owns contacts; mu = 0 when it is frictionless), nullopt for any other term.
  // Observers get it through the module's ModelView.
  [[nodiscard]] virtual std::optional<FrictionLaw> friction_law() const { return std::nullopt; }
  // The per-pair memory a restarted run needs (the contact term's tangential springs), as of
  // the last add_forces, sorted by id pair; empty for a term without memory.
  [[nodiscard]] virtual std::vector<TangentialSpring> tangential_springs(const ParticleSystem& particles) const {
    (void)particles;
    return {};
  }
  // Checkpoints: the term's memory from one step to the next (the contact term: its stiffness,
  // which a rule may have changed, and its springs), so that a resumed run's next add_forces is
  // the uninterrupted run's. A term without memory writes nothing, and says so with
  // resumable(): a term that does not (a plugin's, by default) makes the module keep no
  // checkpoints, rather than resume a run that would then differ from the uninterrupted one.
  [[nodiscard]] virtual bool resumable() const { return false; }
  virtual void write_checkpoint(Sink& state, const ParticleSystem& particles) const {
    (void)state;
    (void)particles;
  }
  virtual void read_checkpoint(const StateReader& state) { (void)state; }
  // What the term adds to the model's time scales (timestep_rule.hpp), from which the step is
  // chosen: a built-in term sets its fields of `inputs`; any other term appends its own
  // scales to inputs.term_scales (e.g. a repulsion's oscillation time), or nothing if it sets
  // none (then its forces must be slow compared with the others' scales).
  virtual void describe_timescales(TimescaleInputs& inputs) const { (void)inputs; }
  // Continues the per-pair memory of an earlier run (particles.from's /final/contacts, the
  // tangential springs); true if the term keeps such memory and took them. Throws
  // std::invalid_argument for springs it cannot take.
  virtual bool restore_tangential_springs(std::span<const TangentialSpring> springs) {
    (void)springs;
    return false;
  }
  // The contact term: true if its pair loop calls ForceContext::riders for its touching pairs.
  [[nodiscard]] virtual bool carries_riders() const { return false; }
  // A term that can add its touching pairs' share inside the contact term's loop; null if not.
  [[nodiscard]] virtual TouchingPairRider* touching_rider() { return nullptr; }
  // True if add_forces honours ForceContext::part, keeping the last evaluation of each part
  // (touching, apart) for the stress and the records; a term that does not is evaluated whole.
  [[nodiscard]] virtual bool splits_at_contact() const { return false; }
  // Numbers about the run so far for its summary (e.g. a solver's iteration counts), by name.
  [[nodiscard]] virtual std::vector<std::pair<std::string, double>> figures() const { return {}; }
  // Throws SimulationError if the last add_forces left something beyond its bound.
  virtual void check_bounds(const BlowUpGuard& guard, const ParticleSystem& particles) const {
    (void)guard;
    (void)particles;
  }
};

// One touching pair as the contact term's loop sees it.
struct TouchingPairGeometry {
  std::uint32_t i = 0;
  std::uint32_t j = 0;
  Vec3 branch = Vec3::Zero();             // r_ij through the pair's image
  Vec3 normal = Vec3::Zero();             // n = r_ij/|r_ij|
  Vec3 relative_velocity = Vec3::Zero();  // v_ij = v_i - v_j(image)
};

// A term's share of the touching pairs, added in the contact term's pair loop: with multiple
// time steps, the lubrication acting in overlap rides along the contacts' substeps instead of
// passing over every pair again (docs/physics.md, "Multiple time steps").
class TouchingPairRider {
 public:
  virtual ~TouchingPairRider() = default;
  TouchingPairRider() = default;
  TouchingPairRider(const TouchingPairRider&) = delete;
  TouchingPairRider& operator=(const TouchingPairRider&) = delete;
  // Before the loop: `threads` per-thread shares (the touching part's records start anew).
  virtual void begin_touching(const ForceContext& context, const ParticleSystem& particles, std::size_t threads) = 0;
  // One touching pair, into the loop's force and torque arrays of `thread`.
  virtual void add_touching(const ParticleSystem& particles, const TouchingPairGeometry& pair, Vec3* force,
                            Vec3* torque, int thread) = 0;
};

}  // namespace thicket::physics
