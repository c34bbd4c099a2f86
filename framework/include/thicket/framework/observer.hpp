#pragma once
#include <cstdint>
#include <string>

#include "thicket/framework/model_view.hpp"
#include "thicket/framework/needs.hpp"
#include "thicket/framework/snapshot.hpp"
#include "thicket/framework/state_reader.hpp"
#include "thicket/framework/sink.hpp"
#include "thicket/framework/summary.hpp"

namespace thicket {

// Facts about the run an observer may need once, before the first snapshot.
struct RunInfo {
  // What the physics models (shear rate, fluid, the contacts' friction law, the force terms):
  // PhysicsModule::model(), the same each snapshot's model() gives.
  ModelView model;
  std::size_t particle_count = 0;
  double timestep = 0.0;  // at the start (an adaptive step may change; each snapshot has its own)
  std::uint64_t seed = 0;
};

// Turns snapshots into measurements. An observer only reads: it gets a const view, writes to
// its own sink group (/observers/<name>/), and cannot change the trajectory.
class Observer {
 public:
  virtual ~Observer() = default;
  Observer() = default;
  Observer(const Observer&) = delete;
  Observer& operator=(const Observer&) = delete;

  // The snapshot data this observer reads; the physics module fills only what due observers need,
  // and the observer's snapshot holds only what this asks for (SnapshotView::restricted_to).
  [[nodiscard]] virtual Needs needs() const = 0;
  virtual void begin_run(const RunInfo& run, Sink& sink) { (void)run; (void)sink; }
  virtual void observe(const SnapshotView& snapshot, Sink& sink) = 0;
  // Write averages to the sink and to the summary under `summary_prefix` (the observer's name).
  virtual void end_run(Sink& sink, Summary& summary, const std::string& summary_prefix) {
    (void)sink; (void)summary; (void)summary_prefix;
  }

  // Checkpoints (docs/output-format.md, "Checkpoints"): everything the observer carries from one
  // observation to the next and into end_run (its accumulators), written into `state` and read
  // back by a resumed run after begin_run, so that the resumed run's series and summary are
  // bitwise the uninterrupted run's. An observer that implements them says so with
  // resumable(); a run with one that does not writes no checkpoint (its facts say why).
  [[nodiscard]] virtual bool resumable() const { return false; }
  virtual void write_checkpoint(Sink& state) const { (void)state; }
  virtual void read_checkpoint(const StateReader& state) { (void)state; }
};

}  // namespace thicket
