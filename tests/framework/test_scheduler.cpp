#include "thicket/framework/scheduler.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <variant>

#include "thicket/framework/memory_sink.hpp"
#include "thicket/framework/simulation_error.hpp"

namespace thicket {
namespace {

// A physics module that only counts: it records how far it was asked to step and what each
// snapshot had to hold, and can be told to blow up at a given step.
class CountingPhysics final : public PhysicsModule {
 public:
  CountingPhysics(double dt, double shear_rate) : dt_(dt), shear_rate_(shear_rate) {
    ids_ = {0, 1};
    radii_ = {0.5, 0.5};
    species_ = {0, 0};
    positions_ = {Vec3(1, 2, 3), Vec3(4, 5, 6)};
    model_.shear_rate = shear_rate;
  }
  const Clock& clock() const override { return clock_; }
  double timestep() const override { return dt_; }
  double shear_rate() const override { return shear_rate_; }
  std::size_t particle_count() const override { return 2; }
  const ModelView& model() const override { return model_; }
  std::int64_t advance(std::int64_t steps) override {
    for (std::int64_t s = 0; s < steps; ++s) {
      if (clock_.step == fail_at) throw SimulationError("particle 1 at step " + std::to_string(clock_.step));
      ++clock_.step;
      clock_.time = static_cast<double>(clock_.step) * dt_;
      clock_.strain = clock_.time * shear_rate_;
    }
    advances.push_back(steps);
    return steps;
  }
  // Holds what is asked for (positions, and empty contacts, near contacts and stress).
  const SnapshotView& snapshot(Needs needs) override {
    view_ = SnapshotView{};
    view_.clock = clock_;
    view_.set_model(model_);
    view_.set_particles(ids_, radii_, species_);
    if (needs.has(Need::positions)) view_.set_positions(positions_);
    if (needs.has(Need::contacts)) view_.set_contacts({});
    if (needs.has(Need::near_contacts)) view_.set_near_contacts({});
    if (needs.has(Need::stress)) view_.set_stress(stress_);
    snapshot_needs.push_back(needs);
    return view_;
  }
  void write_state(Sink&) const override {}
  std::vector<std::pair<std::string, std::string>> facts() const override { return {}; }

  std::vector<std::int64_t> advances;
  std::vector<Needs> snapshot_needs;
  std::int64_t fail_at = -1;

 private:
  double dt_, shear_rate_;
  Clock clock_;
  std::vector<std::uint64_t> ids_;
  std::vector<double> radii_;
  std::vector<std::uint8_t> species_;
  std::vector<Vec3> positions_;
  StressParts stress_;
  ModelView model_;
  SnapshotView view_;
};

class RecordingObserver final : public Observer {
 public:
  RecordingObserver(Needs needs, std::vector<std::int64_t>* steps) : needs_(needs), steps_(steps) {}
  Needs needs() const override { return needs_; }
  void observe(const SnapshotView& snapshot, Sink& sink) override {
    // Exactly its own needs, whatever the other due observers asked for.
    EXPECT_EQ(snapshot.provided().bits(), needs_.bits());
    steps_->push_back(snapshot.clock.step);
    sink.append("value", static_cast<double>(snapshot.clock.step));
  }
  void end_run(Sink& sink, Summary& summary, const std::string& prefix) override {
    sink.set_attribute("ended", std::int64_t{1});
    summary.set(prefix + ".observations", static_cast<std::int64_t>(steps_->size()));
  }

 private:
  Needs needs_;
  std::vector<std::int64_t>* steps_;
};

struct Fixture {
  CountingPhysics physics{0.01, 1.0};  // strain 0.01 per step
  MemorySink root;
  std::vector<std::int64_t> a_steps, b_steps;

  Scheduler make() {
    std::vector<ScheduledObserver> observers;
    observers.push_back({"a", std::make_unique<RecordingObserver>(Need::positions, &a_steps), every_steps(30)});
    observers.push_back({"b", std::make_unique<RecordingObserver>(Need::contacts, &b_steps), every_strain(0.25)});
    return Scheduler(physics, std::move(observers), root, [this] { root.flush(); });
  }
};

TEST(Scheduler, StepsExactlyToEachEventAndSharesOneSnapshot) {
  Fixture f;
  Scheduler scheduler = f.make();
  scheduler.begin(RunInfo{});
  const RunOutcome outcome = scheduler.run(RunLength{.steps = 100}, nullptr);
  EXPECT_TRUE(outcome.completed);
  EXPECT_EQ(outcome.final_clock.step, 100);
  EXPECT_EQ(f.a_steps, (std::vector<std::int64_t>{30, 60, 90}));
  EXPECT_EQ(f.b_steps, (std::vector<std::int64_t>{25, 50, 75, 100}));
  // Seven events (steps 25, 30, 50, 60, 75, 90, 100): exactly one snapshot per event.
  EXPECT_EQ(outcome.events, 7);
  ASSERT_EQ(f.physics.snapshot_needs.size(), 7u);
  // Only what the due observers need: at step 25 only b (contacts) is due.
  EXPECT_TRUE(f.physics.snapshot_needs[0].has(Need::contacts));
  EXPECT_FALSE(f.physics.snapshot_needs[0].has(Need::positions));
  std::int64_t total = 0;
  for (auto n : f.physics.advances) total += n;
  EXPECT_EQ(total, 100);
  // The scheduler writes the clock axes beside each observer's own series.
  const MemorySink& a = f.root.child("a");
  EXPECT_EQ(a.dataset("step").values, (std::vector<double>{30, 60, 90}));
  EXPECT_NEAR(a.dataset("strain").values[1], 0.6, 1e-12);
  EXPECT_EQ(a.dataset("value").shape, (std::vector<std::size_t>{3}));
  EXPECT_GE(f.root.flushes(), 7);
}

TEST(Scheduler, RunsToAStrain) {
  Fixture f;
  Scheduler scheduler = f.make();
  scheduler.begin(RunInfo{});
  const RunOutcome outcome = scheduler.run(RunLength{.steps = -1, .strain = 0.5}, nullptr);
  EXPECT_EQ(outcome.final_clock.step, 50);
  EXPECT_EQ(f.b_steps, (std::vector<std::int64_t>{25, 50}));
}

TEST(Scheduler, ABlowUpIsCaughtAndEverythingBeforeItKept) {
  Fixture f;
  f.physics.fail_at = 70;
  Scheduler scheduler = f.make();
  scheduler.begin(RunInfo{});
  const RunOutcome outcome = scheduler.run(RunLength{.steps = 100}, nullptr);
  EXPECT_FALSE(outcome.completed);
  EXPECT_NE(outcome.failure.find("particle 1"), std::string::npos);
  EXPECT_EQ(f.a_steps, (std::vector<std::int64_t>{30, 60}));
  Summary summary;
  scheduler.finish(summary);
  EXPECT_TRUE(std::holds_alternative<std::int64_t>(f.root.child("a").attribute("ended")));
  EXPECT_EQ(std::get<std::int64_t>(summary.entries().at("b.observations")), 2);
}

// A module whose step size follows a schedule, stopping early at each change as an adaptive
// module does (PhysicsModule::advance).
class ScheduledStepPhysics final : public PhysicsModule {
 public:
  explicit ScheduledStepPhysics(std::function<double(std::int64_t)> dt_of_step) : dt_of_step_(std::move(dt_of_step)) {
    dt_ = dt_of_step_(0);
  }
  const Clock& clock() const override { return clock_; }
  double timestep() const override { return dt_; }
  double shear_rate() const override { return 1.0; }
  std::size_t particle_count() const override { return 0; }
  const ModelView& model() const override { return model_; }
  std::int64_t advance(std::int64_t steps) override {
    for (std::int64_t s = 0; s < steps; ++s) {
      ++clock_.step;
      clock_.time += dt_;
      clock_.strain = clock_.time;
      const double next = dt_of_step_(clock_.step);
      if (next != dt_) {
        dt_ = next;
        return s + 1;
      }
    }
    return steps;
  }
  const SnapshotView& snapshot(Needs needs) override {
    view_ = SnapshotView{};
    view_.clock = clock_;
    if (needs.has(Need::contacts)) view_.set_contacts({});
    return view_;
  }
  void write_state(Sink&) const override {}
  std::vector<std::pair<std::string, std::string>> facts() const override { return {}; }

 private:
  std::function<double(std::int64_t)> dt_of_step_;
  double dt_ = 0.0;
  Clock clock_;
  ModelView model_;
  SnapshotView view_;
};

TEST(Scheduler, StrainEventsAndTheEndFollowAChangingStepSize) {
  // Halved at step 10, then from step 40 (exactly at strain 0.25, an event) four times larger,
  // then back to the first size: events must fire once each, at the first step on or after
  // each multiple of 0.25, and the run must end at the first step reaching strain 1.
  const auto dt_of_step = [](std::int64_t step) {
    if (step < 10) return 0.01;
    if (step < 40) return 0.005;
    if (step < 55) return 0.02;
    return 0.01;
  };
  // The expected steps by walking the same schedule independently.
  std::vector<std::int64_t> expected;
  double strain = 0.0;
  std::int64_t step = 0, end_step = -1;
  double next_event = 0.25;
  while (end_step < 0) {
    strain += dt_of_step(step);
    ++step;
    if (strain >= next_event - 1e-9) {
      expected.push_back(step);
      next_event += 0.25;
    }
    if (strain >= 1.0 - 1e-9) end_step = step;
  }
  ASSERT_EQ(expected.size(), 4u);

  ScheduledStepPhysics physics(dt_of_step);
  MemorySink root;
  std::vector<std::int64_t> seen;
  std::vector<ScheduledObserver> observers;
  observers.push_back({"b", std::make_unique<RecordingObserver>(Need::contacts, &seen), every_strain(0.25)});
  Scheduler scheduler(physics, std::move(observers), root, [&root] { root.flush(); });
  scheduler.begin(RunInfo{});
  const RunOutcome outcome = scheduler.run(RunLength{.steps = -1, .strain = 1.0}, nullptr);
  EXPECT_TRUE(outcome.completed);
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(outcome.final_clock.step, end_step);
  EXPECT_NEAR(outcome.final_clock.strain, 1.0, 1e-9);
}

// An observer that reads the positions (their mean height) but declares only the contacts: the
// mistake the snapshot's accessors catch.
class CarelessObserver final : public Observer {
 public:
  Needs needs() const override { return Need::contacts; }
  void observe(const SnapshotView& snapshot, Sink& sink) override {
    double height = 0.0;
    for (const Vec3& x : snapshot.positions()) height += x.y();
    sink.append("mean_height", height / static_cast<double>(snapshot.particle_count()));
  }
};

TEST(Scheduler, AnObserverReadingWhatItDidNotAskForFailsTheRunNamingTheNeed) {
  // "a" asks for the positions and is due at the same events, so the physics builds them: the
  // careless observer must still not get them, and the run fails at its first event, with what
  // was written before kept.
  CountingPhysics physics(0.01, 1.0);
  MemorySink root;
  std::vector<std::int64_t> a_steps;
  std::vector<ScheduledObserver> observers;
  observers.push_back({"a", std::make_unique<RecordingObserver>(Need::positions, &a_steps), every_steps(30)});
  observers.push_back({"careless", std::make_unique<CarelessObserver>(), every_steps(30)});
  Scheduler scheduler(physics, std::move(observers), root, [&root] { root.flush(); });
  scheduler.begin(RunInfo{});
  const RunOutcome outcome = scheduler.run(RunLength{.steps = 100}, nullptr);
  EXPECT_FALSE(outcome.completed);
  EXPECT_FALSE(outcome.write_failed);  // the observer's mistake, not the output's
  EXPECT_EQ(outcome.failure,
            "observer 'careless': snapshot: positions were not requested (the observer's needs() lacks "
            "Need::positions)");
  EXPECT_EQ(outcome.final_clock.step, 30);
  ASSERT_EQ(physics.snapshot_needs.size(), 1u);
  EXPECT_TRUE(physics.snapshot_needs[0].has(Need::positions));  // built for "a"
  EXPECT_EQ(a_steps, (std::vector<std::int64_t>{30}));
  EXPECT_FALSE(root.child("careless").has_dataset("mean_height"));
  Summary summary;
  scheduler.finish(summary);  // end_run still runs after the failure
  EXPECT_EQ(std::get<std::int64_t>(summary.entries().at("a.observations")), 1);
}

TEST(Scheduler, AnObserverThatAsksForWhatItReadsRuns) {
  CountingPhysics physics(0.01, 1.0);
  MemorySink root;
  std::vector<ScheduledObserver> observers;
  class Careful final : public Observer {
   public:
    Needs needs() const override { return Need::positions; }
    void observe(const SnapshotView& snapshot, Sink& sink) override {
      double height = 0.0;
      for (const Vec3& x : snapshot.positions()) height += x.y();
      sink.append("mean_height", height / static_cast<double>(snapshot.particle_count()));
    }
  };
  observers.push_back({"careful", std::make_unique<Careful>(), every_steps(50)});
  Scheduler scheduler(physics, std::move(observers), root, [&root] { root.flush(); });
  scheduler.begin(RunInfo{});
  const RunOutcome outcome = scheduler.run(RunLength{.steps = 100}, nullptr);
  EXPECT_TRUE(outcome.completed) << outcome.failure;
  EXPECT_EQ(root.child("careful").dataset("mean_height").values, (std::vector<double>{3.5, 3.5}));
}

}  // namespace
}  // namespace thicket
