#include "thicket/framework/scheduler.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "thicket/framework/simulation_error.hpp"

namespace thicket {

Scheduler::Scheduler(PhysicsModule& physics, std::vector<ScheduledObserver> observers, Sink& observer_root,
                     std::function<void()> flush)
    : physics_(physics), observers_(std::move(observers)), observer_root_(observer_root), flush_(std::move(flush)) {}

RunOutcome Scheduler::run(const RunInfo& info, RunLength length, ProgressReporter* progress) {
  using clock_type = std::chrono::steady_clock;
  const auto started = clock_type::now();
  const StepRate rate{physics_.timestep(), physics_.shear_rate() * physics_.timestep()};

  const std::int64_t start_step = physics_.clock().step;
  const std::int64_t total_steps =
      length.steps >= 0 ? length.steps : first_step_reaching(length.strain, rate);
  const std::int64_t end_step = start_step + total_steps;

  for (auto& scheduled : observers_) {
    scheduled.observer->begin_run(info, observer_root_.group(scheduled.name));
  }
  flush_();

  RunOutcome outcome;
  // Progress is reported between chunks; a chunk aims at ~0.25 s of wall time so the bar
  // moves smoothly. Chunking never changes the trajectory: advance(a + b) == advance(a), advance(b).
  std::int64_t chunk = 16;
  try {
    while (physics_.clock().step < end_step) {
      const Clock& now = physics_.clock();
      std::int64_t steps = end_step - now.step;
      for (const auto& scheduled : observers_) {
        steps = std::min(steps, scheduled.trigger->steps_until_next(now, rate));
      }
      const bool event_possible = steps <= chunk;
      steps = std::min(steps, chunk);

      const auto before = clock_type::now();
      physics_.advance(steps);
      const double seconds = std::chrono::duration<double>(clock_type::now() - before).count();
      if (seconds < 0.1 && steps == chunk) chunk *= 2;
      if (seconds > 0.5 && chunk > 1) chunk /= 2;

      const Clock& after = physics_.clock();
      if (event_possible) {
        Needs needs;
        std::vector<ScheduledObserver*> due;
        for (auto& scheduled : observers_) {
          if (scheduled.trigger->fires(after, rate)) {
            due.push_back(&scheduled);
            needs |= scheduled.observer->needs();
          }
        }
        if (!due.empty()) {
          const SnapshotView& snapshot = physics_.snapshot(needs);
          for (ScheduledObserver* scheduled : due) {
            Sink& sink = observer_root_.group(scheduled->name);
            // The clock axes last: after a kill mid-event they are the shortest series, so their
            // length counts the complete observations (docs/output-format.md, "Durability").
            scheduled->observer->observe(snapshot, sink);
            sink.append("strain", after.strain);
            sink.append("step", static_cast<double>(after.step));
            sink.append("time", after.time);
          }
          flush_();
          ++outcome.events;
        }
      }
      if (progress != nullptr) {
        progress->update(after, static_cast<double>(after.step - start_step) / static_cast<double>(std::max<std::int64_t>(total_steps, 1)));
      }
    }
    outcome.completed = true;
  } catch (const SimulationError& error) {
    outcome.failure = error.what();
    flush_();
  }
  outcome.final_clock = physics_.clock();
  outcome.wall_seconds = std::chrono::duration<double>(clock_type::now() - started).count();
  if (progress != nullptr) progress->finish(outcome.final_clock);
  return outcome;
}

void Scheduler::finish(Summary& summary) {
  for (auto& scheduled : observers_) {
    scheduled.observer->end_run(observer_root_.group(scheduled.name), summary, scheduled.name);
  }
  flush_();
}

}  // namespace thicket
