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
  std::string failure;  // the SimulationError message when not completed
};

// Steps the physics exactly to the next event, builds one snapshot holding what the due
// observers need, hands it to each, and flushes the output (after OpenMM's reporters).
class Scheduler {
 public:
  Scheduler(PhysicsModule& physics, std::vector<ScheduledObserver> observers, Sink& observer_root,
            std::function<void()> flush);
  // Runs to the end or to a SimulationError (which is caught, recorded and returned).
  RunOutcome run(const RunInfo& info, RunLength length, ProgressReporter* progress);
  // Calls each observer's end_run (after run(), also after a failure).
  void finish(Summary& summary);

 private:
  PhysicsModule& physics_;
  std::vector<ScheduledObserver> observers_;
  Sink& observer_root_;
  std::function<void()> flush_;
};

}  // namespace thicket
