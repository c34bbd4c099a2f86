#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "thicket/framework/observer.hpp"
#include "thicket/framework/physics_module.hpp"
#include "thicket/framework/progress.hpp"
#include "thicket/framework/sink.hpp"
#include "thicket/framework/state_reader.hpp"
#include "thicket/framework/stop_request.hpp"
#include "thicket/framework/summary.hpp"
#include "thicket/framework/trigger.hpp"

namespace thicket {

// An observer with its trigger and its place in the output.
struct ScheduledObserver {
  std::string name;  // group /observers/<name>/ and summary prefix
  std::unique_ptr<Observer> observer;
  TriggerPtr trigger;
};

// When the run ends: after a number of steps, or at a strain.
// The step and the strain one step adds, as the module stands now.
[[nodiscard]] StepRate step_rate_of(const PhysicsModule& physics);

struct RunLength {
  std::int64_t steps = -1;  // used when >= 0
  double strain = 0.0;      // used when steps < 0
};

struct RunOutcome {
  Clock final_clock;
  std::int64_t events = 0;
  double wall_seconds = 0.0;
  bool completed = false;
  std::string failure;     // why it stopped early: the SimulationError's or the write error's message
  bool write_failed = false;  // the output could not be written (a full disk, an I/O error)
  int stop_signal = 0;     // the signal that stopped it (SIGINT, SIGTERM, SIGHUP); 0: none
  // Why the scene's own rule ended it early (RunStoppedByScene's message); empty: it did not.
  // Not a failure, and not complete.
  std::string stopped_by_scene;
};

// What the scheduler consults between chunks, besides the observers' triggers.
struct RunControl {
  const StopRequest* stop = nullptr;  // a stop asked for (by a signal): the run ends after the chunk
  // Called after every chunk, once its events are written and flushed (the run's checkpoints).
  std::function<void(const Clock&)> after_chunk;
};

// Steps the physics exactly to the next event, builds one snapshot holding what the due
// observers need, hands each its own needs of it, and flushes the output (after OpenMM's
// reporters).
class Scheduler {
 public:
  Scheduler(PhysicsModule& physics, std::vector<ScheduledObserver> observers, Sink& observer_root,
            std::function<void()> flush);
  // Calls each observer's begin_run; the run starts at the physics' clock now.
  void begin(const RunInfo& info);
  // Runs to the end, to a SimulationError, a RunStoppedByScene, an observer's
  // UnrequestedSnapshotData or a write error (caught, recorded and returned), or to a stop request.
  RunOutcome run(RunLength length, ProgressReporter* progress, const RunControl& control = {});
  // Calls each observer's end_run (after run(), also after a failure).
  void finish(Summary& summary);

  // The first observer that keeps no checkpoint, as "observer 'name'"; empty when all do.
  [[nodiscard]] std::string not_resumable_because() const;
  // The observers' states, the events so far and the clock the run started at (after begin).
  void write_checkpoint(Sink& state) const;
  // A resumed run: after begin(), the state a checkpoint recorded.
  void read_checkpoint(const StateReader& state);

 private:
  PhysicsModule& physics_;
  std::vector<ScheduledObserver> observers_;
  Sink& observer_root_;
  std::function<void()> flush_;
  Clock started_at_;        // where run.steps and the progress count from
  std::int64_t events_ = 0;  // events of the whole run, a resumed one's included
};

}  // namespace thicket
