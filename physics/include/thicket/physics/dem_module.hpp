#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "thicket/framework/physics_module.hpp"
#include "thicket/physics/adaptive_timestep.hpp"
#include "thicket/physics/blow_up_guard.hpp"
#include "thicket/physics/force_term.hpp"
#include "thicket/physics/integrator_parameters.hpp"
#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/neighbour_list.hpp"
#include "thicket/physics/pair_force_buffers.hpp"
#include "thicket/physics/particle_system.hpp"
#include "thicket/physics/shear_compression.hpp"
#include "thicket/physics/stiffness_rule.hpp"
#include "thicket/physics/velocity_verlet.hpp"

namespace thicket::physics {

// integrator.multiple_timestep (r-RESPA, Tuckerman, Berne & Martyna 1992): the terms named
// `inner_terms` act on substeps of the step, the others once per step (docs/physics.md,
// "Multiple time steps").
struct MultipleTimestepOptions {
  std::vector<std::string> inner_terms;
  // Terms whose touching pairs act on the inner step and their other pairs on the outer one
  // (ForceTerm::splits_at_contact: the lubrication, the contacts' dashpot).
  std::vector<std::string> split_terms;
  // The largest substep: a step of dt takes ceil(dt/substep_limit) equal substeps.
  double substep_limit = 0.0;
  // With a stiffness rule and a stiff inner term, the substep limit at a given k_n.
  std::function<double(double)> substep_limit_for_stiffness;
};

struct DemOptions {
  double timestep = 1e-4;
  double fluid_viscosity = 1.0;  // eta_f, for the snapshot's stress units
  // Verlet-list skin in units of the smallest diameter (integrator.neighbour_skin).
  double neighbour_skin = IntegratorParameters{}.neighbour_skin;
  // Threads of the pair loops and the per-particle updates (OpenMP). Results are bitwise the
  // same for the same count, and agree to round-off between counts.
  int threads = 1;
  BlowUpBounds bounds;
  // `timestep: auto` adapting to the motion, with `timestep` as its ceiling; none: fixed.
  std::optional<AdaptiveTimestepSettings> adaptive;
  // `forces.contact.stiffness: auto`: the rule (it needs a term with AdjustableStiffness), and
  // the auto step, the adaptive step's ceiling, at a given k_n: the step follows k_n.
  std::optional<StiffnessRuleSettings> stiffness_rule;
  std::function<double(double)> timestep_for_stiffness;
  // The facts of the step (time scales, step, rule, limit) at a given k_n: with the rule they
  // describe the k_n held at the end, not the initial one.
  std::function<std::vector<std::pair<std::string, std::string>>(double)> step_facts_for_stiffness;
  // Absent: one velocity-Verlet step for every term.
  std::optional<MultipleTimestepOptions> multiple_timestep;
  // `compression`: the box shrinks under shear until the volume fraction reaches its target.
  std::optional<ShearCompression> compression;
  // Facts about how the scene was turned into this module (time step choice, packing ...).
  std::vector<std::pair<std::string, std::string>> facts;
};

// The discrete-element model the scheduler drives: particles in a Lees-Edwards box, the
// force terms the scene names, a velocity-Verlet step, and a blow-up check after every step.
// A scene without pair terms builds no neighbour list. A scene with a hydrodynamic term (drag,
// lubrication) models a fluid, and its stress then includes the fluid's parts (fluid_stress.hpp).
class DemModule final : public PhysicsModule {
 public:
  // Evaluates the initial forces (so the first half kick has them) and checks the initial
  // state; throws SimulationError at step 0 if it is already beyond the bounds.
  DemModule(ParticleSystem particles, LeesEdwardsBox box, std::vector<std::unique_ptr<ForceTerm>> terms,
            DemOptions options);

  [[nodiscard]] const Clock& clock() const override { return clock_; }
  [[nodiscard]] double timestep() const override { return integrator_.timestep(); }
  [[nodiscard]] double shear_rate() const override { return box_.shear_rate(); }
  [[nodiscard]] std::size_t particle_count() const override { return particles_.size(); }
  // From the terms (their names, the contact term's friction law, whether one models the fluid)
  // and the flow, as the module was built.
  [[nodiscard]] const ModelView& model() const override { return model_; }
  // Stops early when the adaptive step changes size (PhysicsModule::advance).
  std::int64_t advance(std::int64_t steps) override;
  [[nodiscard]] const SnapshotView& snapshot(Needs needs) override;
  void write_state(Sink& group) const override;
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> facts() const override;
  [[nodiscard]] std::vector<std::pair<std::string, double>> figures() const override;
  // Empty unless a force term keeps no checkpoints (ForceTerm::resumable).
  [[nodiscard]] std::string not_resumable_because() const override;
  // Every particle array in its order (positions unwrapped, velocities after the last full
  // step, the forces of the last evaluation: those of the half-step velocities), the box, the
  // neighbour list, each term's memory, the step and its adaptive and stiffness state.
  void write_checkpoint(Sink& state) const override;
  // On a module built from the same scene; replaces its state by the checkpoint's.
  void read_checkpoint(const StateReader& state) override;

  // The integrated state. Its positions move continuously between neighbour-list builds and
  // are wrapped into the box only at a build (NeighbourList, PairFrame), so they may lie
  // outside the box; wrapped_particles() has them inside, as observers see them.
  [[nodiscard]] const ParticleSystem& particles() const { return particles_; }
  // A copy of the state with the positions (and velocities) wrapped into the box.
  [[nodiscard]] ParticleSystem wrapped_particles() const;
  [[nodiscard]] const LeesEdwardsBox& box() const { return box_; }
  [[nodiscard]] const NeighbourList* neighbour_list() const { return neighbours_ ? &*neighbours_ : nullptr; }
  // eta_f of the suspending fluid if a term models one, nullopt for a dry scene.
  [[nodiscard]] std::optional<double> suspending_fluid_viscosity() const { return fluid_viscosity_; }
  // The adaptive step's changes so far (empty for a fixed step).
  [[nodiscard]] std::span<const TimestepChange> timestep_changes() const;
  // The stiffness rule (null unless `stiffness: auto`).
  [[nodiscard]] const StiffnessRule* stiffness_rule() const { return stiffness_rule_ ? &*stiffness_rule_ : nullptr; }
  // The volume fraction now: the solid volume over the box's.
  [[nodiscard]] double volume_fraction() const;
  // Substeps of the inner terms per step (1 without integrator.multiple_timestep).
  [[nodiscard]] std::int64_t substeps() const { return substeps_; }

 private:
  void step();
  // The first kick of `integrator`'s step (of the particles' forces), the neighbour list's
  // displacements and the drift, in one pass over the particles.
  void kick_and_drift(const VelocityVerlet& integrator);
  // The step's last kick with these forces, returning the largest step fraction of the motion
  // (the blow-up guard's measure, taken in the same pass).
  double last_kick(std::span<const Vec3> forces, std::span<const Vec3> torques);
  // After a drift to `time`: the compression's box, then the neighbour list (rebuilt if the
  // motion asks for it) or the positions wrapped into the box.
  void settle_positions(double time);
  void rebuild_neighbours();
  void wrap_into_box(ParticleSystem& particles) const;
  // A term to evaluate, and which of its pairs.
  struct TermCall {
    ForceTerm* term = nullptr;
    PairPart part = PairPart::all;
    bool with_riders = false;  // hands the term riders_ (ForceContext::riders)
  };
  // The forces of `calls` into the particles' arrays (cleared first), evaluated with step `dt`.
  void evaluate_forces(std::span<const TermCall> calls, double dt, bool advance_history = true,
                       bool keep_records = true);
  // Every term's forces: with multiple time steps the outer terms' into outer_force_.
  void evaluate_all_forces(bool advance_history);
  void evaluate_outer_forces(bool advance_history = true);
  // The step size, and with multiple time steps the substeps that fit it.
  void set_timestep(double timestep);
  // Shrinks the box and the positions to the compression's size at `strain` (a no-op once it
  // is reached), keeping every velocity relative to the imposed flow.
  void compress_to(double strain);
  // After a step: the stiffness rule's window; true when k_n (and so the step) changed.
  bool update_stiffness();
  // k_n and the steps that follow it, from the next step on.
  void follow_stiffness(double stiffness);
  // Throws RunStoppedByScene when the settled rule is off target and the scene asks to stop.
  void stop_if_stiffness_off_target() const;
  // The guard's checks; returns the largest step motion |v - u_inf| dt / d.
  double check_state() const;
  // The same, given the largest step fraction measured after the last kick.
  double check_state(double largest_fraction) const;
  [[nodiscard]] ForceContext force_context(double dt);

  ParticleSystem particles_;
  LeesEdwardsBox box_;
  std::vector<std::unique_ptr<ForceTerm>> terms_;
  // With multiple time steps the inner and the outer terms, each in the registry's order;
  // without, every term is an inner one.
  std::vector<TermCall> inner_terms_;
  std::vector<TermCall> outer_terms_;
  // Split terms whose touching pairs ride along the inner contact term's loop.
  std::vector<TouchingPairRider*> riders_;
  std::vector<std::string> rider_names_;
  std::optional<NeighbourList> neighbours_;
  PairForceBuffers buffers_;
  std::optional<double> fluid_viscosity_;
  VelocityVerlet integrator_;
  // With multiple time steps: the substep's integrator (step dt/substeps_), the largest
  // substep, and the outer terms' forces and torques of the last step.
  std::optional<VelocityVerlet> substep_integrator_;
  double substep_limit_ = 0.0;
  std::int64_t substeps_ = 1;
  std::vector<Vec3> outer_force_;
  std::vector<Vec3> outer_torque_;
  DemOptions options_;
  std::optional<AdaptiveTimestep> adaptive_;
  std::optional<StiffnessRule> stiffness_rule_;
  AdjustableStiffness* adjustable_ = nullptr;
  std::vector<double> timestep_after_stiffness_change_;  // the ceiling after each rule change
  double solid_volume_ = 0.0;
  Clock clock_;
  // The clock at the last change of step size: time = time_base_ + (step - step_base_) dt,
  // from the step count (no sum that drifts over millions of steps).
  std::int64_t step_base_ = 0;
  double time_base_ = 0.0;
  double last_step_fraction_ = 0.0;

  ModelView model_;
  // What the last snapshot() handed out.
  SnapshotView view_;
  std::vector<ContactRecord> contact_records_;
  std::vector<ContactRecord> near_records_;
  std::vector<Vec3> wrapped_positions_;
  std::vector<Vec3> wrapped_velocities_;
  StressParts stress_;
};

// -(1/V) sum_i m_i (v_i - u_inf(x_i)) (x) (v_i - u_inf(x_i)): momentum carried by the velocity
// fluctuations, negative on the diagonal like a pressure.
[[nodiscard]] Mat3 kinetic_stress(const ParticleSystem& particles, const LeesEdwardsBox& box);

}  // namespace thicket::physics
