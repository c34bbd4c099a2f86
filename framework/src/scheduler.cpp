#include "thicket/framework/scheduler.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "thicket/framework/simulation_error.hpp"

namespace thicket {

Scheduler::Scheduler(PhysicsModule& physics, std::vector<ScheduledObserver> observers, Sink& observer_root,
                     std::function<void()> flush)
    : physics_(physics), observers_(std::move(observers)), observer_root_(observer_root), flush_(std::move(flush)) {}

StepRate step_rate_of(const PhysicsModule& physics) {
  return {.timestep = physics.timestep(), .strain_per_step = physics.shear_rate() * physics.timestep()};
}

void Scheduler::begin(const RunInfo& info) {
  started_at_ = physics_.clock();
  events_ = 0;
  for (auto& scheduled : observers_) {
    scheduled.observer->begin_run(info, observer_root_.group(scheduled.name));
  }
  flush_();
}

std::string Scheduler::not_resumable_because() const {
  for (const auto& scheduled : observers_) {
    if (!scheduled.observer->resumable()) return "observer '" + scheduled.name + "' keeps no checkpoint";
  }
  return {};
}

void Scheduler::write_checkpoint(Sink& state) const {
  write_value(state, "events", events_);
  write_clock(state.group("started_at"), started_at_);
  Sink& observers = state.group("observers");
  for (const auto& scheduled : observers_) scheduled.observer->write_checkpoint(observers.group(scheduled.name));
}

void Scheduler::read_checkpoint(const StateReader& state) {
  events_ = state.integer("events");
  started_at_ = state.group("started_at").clock();
  const StateReader observers = state.group("observers");
  for (auto& scheduled : observers_) scheduled.observer->read_checkpoint(observers.group(scheduled.name));
}

RunOutcome Scheduler::run(RunLength length, ProgressReporter* progress, const RunControl& control) {
  using clock_type = std::chrono::steady_clock;
  const auto started = clock_type::now();
  const auto rate_now = [this] { return step_rate_of(physics_); };

  const std::int64_t start_step = started_at_.step;
  const double start_strain = started_at_.strain;
  // Steps left: a step count is exact; a strain is re-planned at the current step size, which
  // an adaptive module may change between chunks (PhysicsModule::advance).
  const auto steps_left = [&](const Clock& now, const StepRate& rate) {
    return length.steps >= 0 ? start_step + length.steps - now.step : steps_to_strain(length.strain, now, rate);
  };
  const auto fraction_done = [&](const Clock& now) {
    if (length.steps >= 0) return static_cast<double>(now.step - start_step) / static_cast<double>(std::max<std::int64_t>(length.steps, 1));
    const double span = length.strain - start_strain;
    return span > 0.0 ? (now.strain - start_strain) / span : 1.0;
  };

  RunOutcome outcome;
  // A failure that is not the output's: what was written before it is kept.
  const auto end_keeping_output = [&](const char* why) {
    outcome.failure = why;
    try {
      flush_();
    } catch (const std::exception& flush_error) {
      outcome.failure += std::string("; writing the output failed too: ") + flush_error.what();
      outcome.write_failed = true;
    }
  };
  // Progress is reported between chunks; a chunk aims at ~0.25 s of wall time so the bar
  // moves smoothly. Chunking never changes the trajectory: advance(a + b) == advance(a), advance(b).
  std::int64_t chunk = 16;
  try {
    for (;;) {
      const Clock& now = physics_.clock();
      // Every step of the chunk has this size, so the events are planned and checked with it.
      const StepRate rate = rate_now();
      std::int64_t steps = steps_left(now, rate);
      if (steps <= 0) break;
      for (const auto& scheduled : observers_) {
        steps = std::min(steps, scheduled.trigger->steps_until_next(now, rate));
      }
      steps = std::min(steps, chunk);

      const auto before = clock_type::now();
      const std::int64_t taken = physics_.advance(steps);
      const double seconds = std::chrono::duration<double>(clock_type::now() - before).count();
      if (seconds < 0.1 && taken == chunk) chunk *= 2;
      if (seconds > 0.5 && chunk > 1) chunk /= 2;

      const Clock& after = physics_.clock();
      // A trigger fires only at the clock it planned, so asking at every stop (also an early
      // one, at a time-step change) finds exactly the due observers.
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
          // Each observer sees only what it asked for, so one that reads what it did not ask for
          // fails whether or not another due observer asked for it.
          try {
            scheduled->observer->observe(snapshot.restricted_to(scheduled->observer->needs()), sink);
          } catch (const UnrequestedSnapshotData& error) {
            throw UnrequestedSnapshotData(error.need(), "observer '" + scheduled->name + "': " + error.what());
          }
          sink.append("strain", after.strain);
          sink.append("step", static_cast<double>(after.step));
          sink.append("time", after.time);
        }
        flush_();
        ++events_;
      }
      if (progress != nullptr) {
        progress->update(after, fraction_done(after));
      }
      if (control.after_chunk) control.after_chunk(after);
      // A stop asked for in the last chunk finds nothing left to stop: the run is complete.
      if (control.stop != nullptr && control.stop->requested() && steps_left(after, rate_now()) > 0) {
        outcome.stop_signal = control.stop->signal_number();
        break;
      }
    }
    outcome.completed = outcome.stop_signal == 0;
  } catch (const RunStoppedByScene& stop) {
    outcome.stopped_by_scene = stop.what();
    try {
      flush_();
    } catch (const std::exception& flush_error) {
      outcome.failure = std::string("writing the output failed: ") + flush_error.what();
      outcome.write_failed = true;
    }
  } catch (const SimulationError& error) {
    end_keeping_output(error.what());
  } catch (const UnrequestedSnapshotData& error) {
    // An observer's mistake (it reads what its needs() do not ask for) ends the run as a blow-up does.
    end_keeping_output(error.what());
  } catch (const std::exception& error) {
    // The output (or a checkpoint) could not be written: a full disk, an I/O error.
    outcome.failure = std::string("writing the output failed: ") + error.what();
    outcome.write_failed = true;
  }
  outcome.events = events_;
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
