#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "thicket/framework/clock.hpp"
#include "thicket/framework/model_view.hpp"
#include "thicket/framework/needs.hpp"
#include "thicket/framework/sink.hpp"
#include "thicket/framework/snapshot.hpp"
#include "thicket/framework/state_reader.hpp"

namespace thicket {

// The simulated system and how it advances. It knows nothing of observers or triggers.
class PhysicsModule {
 public:
  virtual ~PhysicsModule() = default;
  PhysicsModule() = default;
  PhysicsModule(const PhysicsModule&) = delete;
  PhysicsModule& operator=(const PhysicsModule&) = delete;

  [[nodiscard]] virtual const Clock& clock() const = 0;
  [[nodiscard]] virtual double timestep() const = 0;
  [[nodiscard]] virtual double shear_rate() const = 0;
  [[nodiscard]] virtual std::size_t particle_count() const = 0;
  // What observers may know of the model (ModelView); fixed for the module's life, and the one
  // every snapshot() points to.
  [[nodiscard]] virtual const ModelView& model() const = 0;

  // Advance up to `steps` steps, every one with the time step timestep() returned before the
  // call, and return how many were taken. A module whose time step adapts to the state stops
  // early, after the step that decided the change; timestep() then returns the new step. (The
  // scheduler plans events in steps of one size, so the size changes only between calls.)
  // Throws SimulationError when the state blows up.
  virtual std::int64_t advance(std::int64_t steps) = 0;
  // A view holding at least `needs`. Building it must not change the trajectory. Valid until
  // the next call of advance() or snapshot().
  [[nodiscard]] virtual const SnapshotView& snapshot(Needs needs) = 0;
  // The state a later run can start from (/final/: id, position, diameter, velocity, ...).
  virtual void write_state(Sink& group) const = 0;
  // Facts to report before the run and in the summary (e.g. {"timestep.limit", "contact time"}).
  [[nodiscard]] virtual std::vector<std::pair<std::string, std::string>> facts() const = 0;
  // Numbers the run chose or reached, for the summary (`physics.<key>`), e.g. the contact
  // stiffness a rule settled on; as of the call.
  [[nodiscard]] virtual std::vector<std::pair<std::string, double>> figures() const { return {}; }

  // Checkpoints (docs/output-format.md, "Checkpoints"): the whole state the next step depends
  // on, such that read_checkpoint on a module built from the same scene continues bitwise as
  // the module that wrote it would have (at the same thread count). A module that cannot says
  // why in not_resumable_because() (empty when it can).
  [[nodiscard]] virtual std::string not_resumable_because() const { return "this physics module keeps no checkpoints"; }
  virtual void write_checkpoint(Sink& state) const { (void)state; }
  virtual void read_checkpoint(const StateReader& state) { (void)state; }
};

}  // namespace thicket
