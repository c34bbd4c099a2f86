#include "thicket/framework/simulation_run.hpp"

#include <cmath>
#include <filesystem>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/hdf5_output.hpp"
#include "thicket/framework/version.hpp"

namespace thicket {

TriggerPtr observer_trigger(const Settings& entry) {
  TriggerPtr when;
  if (entry.has("every")) {
    const Settings& every = entry.section("every");
    when = every.has("steps") ? every_steps(every.integer("steps")) : every_strain(every.real("strain"));
  } else {
    when = at_strains(entry.section("at").reals("strains"));
  }
  const double warm_up = entry.has("after") ? entry.section("after").real("strain") : 0.0;
  if (warm_up <= 0.0) return when;
  std::vector<TriggerPtr> both;
  both.push_back(std::move(when));
  both.push_back(after_strain(warm_up));
  return all_of(std::move(both));
}

namespace {
void check_output_path(const Settings& scene, const RunOptions& options) {
  if (!options.overwrite && std::filesystem::exists(options.output_path)) {
    const Settings& output = scene.section("output");
    throw ConfigError(output.location("file"), "output.file",
                      "an output file that does not exist yet (or --overwrite / output.overwrite: true)",
                      "existing file '" + options.output_path + "'");
  }
}
}  // namespace

double scene_shear_rate(const Settings& scene) {
  if (!scene.has("flow")) return 0.0;
  const Settings& flow = scene.section("flow");
  return flow.has("shear_rate") ? flow.real("shear_rate") : 0.0;
}

void check_run_settings(const Settings& scene, const RunOptions& options) {
  check_output_path(scene, options);
  const double shear_rate = scene_shear_rate(scene);
  const Settings& run = scene.section("run");
  if (shear_rate <= 0.0 && run.has("strain")) {
    run.fail("strain", "run.steps when flow.shear_rate is 0 (no strain accumulates)", "run.strain");
  }
  if (shear_rate > 0.0) return;
  for (const Settings& entry : scene.sections("observers")) {
    if (entry.has("every") && entry.section("every").has("strain")) {
      entry.section("every").fail("strain", "every: {steps: n} when flow.shear_rate is 0", "a strain interval");
    }
    if (entry.has("at")) entry.fail("at", "every: {steps: n} when flow.shear_rate is 0", "at: strains");
    if (entry.has("after") && entry.section("after").real("strain") > 0.0) {
      entry.section("after").fail("strain", "no warm-up strain when flow.shear_rate is 0", "a strain");
    }
  }
}

namespace {
// A strain that the step cannot resolve would run 0 steps and still say `complete`; one that
// takes more steps than a run can count would overflow the step counter. Both are refused
// before the output file exists, at the key that sets the length.
void check_run_length(const Settings& run, double strain, const PhysicsModule& physics) {
  const StepRate rate = step_rate_of(physics);
  const double span = strain - physics.clock().strain;
  // Checked first: steps_to_strain cannot count more steps than an int64 holds.
  constexpr double max_steps = 1e15;  // far below 2^63, and years of any run
  if (span / rate.strain_per_step > max_steps) {
    run.fail("strain",
             "a run of at most " + number_text(max_steps) + " time steps (dt = " + number_text(rate.timestep) +
                 " makes it " + number_text(span / rate.strain_per_step) +
                 "; a larger integrator.timestep or a shorter run)",
             number_text(strain));
  }
  if (steps_to_strain(strain, physics.clock(), rate) == 0) {
    run.fail("strain",
             "a strain of at least one time step beyond the start (dt x shear rate = " +
                 number_text(rate.strain_per_step) + ", starting at strain " + number_text(physics.clock().strain) +
                 ")",
             number_text(strain));
  }
}
}  // namespace

SimulationRun::SimulationRun(const Scene& scene, const Registry& registry, RunOptions options)
    : scene_(scene), options_(std::move(options)) {
  const Settings& root = scene.root;
  seed_ = static_cast<std::uint64_t>(root.integer("seed"));
  const Settings& run = root.section("run");
  if (run.has("steps")) {
    length_.steps = run.integer("steps");
  } else {
    length_.strain = run.real("strain");
  }
  for (const Settings& entry : root.sections("observers")) {
    ScheduledObserver scheduled;
    const std::string type = entry.text("type");
    scheduled.name = entry.text("name").empty() ? type : entry.text("name");
    scheduled.observer = registry.make_observer(type, entry);
    scheduled.trigger = observer_trigger(entry);
    observers_.push_back(std::move(scheduled));
  }
  check_run_settings(root, options_);
  physics_ = registry.make_physics(root);
  if (length_.steps < 0) check_run_length(run, length_.strain, *physics_);
}

SimulationRun::~SimulationRun() = default;

double SimulationRun::end_strain() const {
  if (length_.steps < 0) return length_.strain;
  return static_cast<double>(length_.steps) * physics_->timestep() * physics_->shear_rate();
}

RunReport SimulationRun::execute(ProgressReporter* progress) {
  Hdf5Output output(options_.output_path,
                    options_.overwrite ? Hdf5Output::Mode::overwrite : Hdf5Output::Mode::create_new);
  Sink& root = output.root();
  root.set_attribute("format", std::string_view("thicket-run"));
  root.set_attribute("format_version", std::int64_t{1});
  root.set_attribute("thicket_version", std::string_view(THICKET_VERSION));
  root.set_attribute("git_commit", std::string_view(thicket::git_commit()));
  root.set_attribute("seed", static_cast<std::int64_t>(seed_));
  root.set_attribute("status", std::string_view("running"));
  root.write_text("scene", scene_.resolved_yaml);
  Sink& facts = root.group("facts");
  for (const auto& [key, value] : physics_->facts()) facts.set_attribute(key, std::string_view(value));
  output.flush();

  RunInfo info;
  info.scene = &scene_.root;
  info.particle_count = physics_->particle_count();
  info.timestep = physics_->timestep();
  info.shear_rate = physics_->shear_rate();
  info.seed = seed_;

  Scheduler scheduler(*physics_, std::move(observers_), root.group("observers"), [&output] { output.flush(); });
  RunReport report;
  report.outcome = scheduler.run(info, length_, progress);
  scheduler.finish(report.summary);

  const RunOutcome& outcome = report.outcome;
  if (outcome.completed) {
    physics_->write_state(root.group("final"));
    root.set_attribute("status", std::string_view("complete"));
  } else {
    // The state at the failure is kept for diagnosis, but not as /final/: a later run must not
    // start from a blown-up configuration by accident.
    physics_->write_state(root.group("failed_state"));
    root.set_attribute("status", std::string_view("failed: " + outcome.failure));
  }
  // The facts again as they stand at the end (a step or stiffness that changed on the way).
  for (const auto& [key, value] : physics_->facts()) facts.set_attribute(key, std::string_view(value));
  for (const auto& [key, value] : physics_->figures()) facts.set_attribute(key, value);
  output.flush();

  Summary& summary = report.summary;
  const auto steps = outcome.final_clock.step;
  const auto particles = static_cast<double>(physics_->particle_count());
  summary.set("run.status", std::string(outcome.completed ? "complete" : "failed"));
  summary.set("run.steps", static_cast<std::int64_t>(steps));
  summary.set("run.dt", physics_->timestep());
  summary.set("run.particles", static_cast<std::int64_t>(physics_->particle_count()));
  summary.set("run.wall_seconds", outcome.wall_seconds);
  summary.set("run.particle_steps_per_second",
              outcome.wall_seconds > 0 ? particles * static_cast<double>(steps) / outcome.wall_seconds : 0.0);
  summary.set("run.final_strain", outcome.final_clock.strain);
  summary.set("run.events", outcome.events);
  summary.set("run.seed", static_cast<std::int64_t>(seed_));
  summary.set("run.output", options_.output_path);
  for (const auto& [key, value] : physics_->facts()) summary.set("physics." + key, value);
  for (const auto& [key, value] : physics_->figures()) summary.set("physics." + key, value);
  if (!outcome.completed) summary.set("run.failure", outcome.failure);
  return report;
}

}  // namespace thicket
