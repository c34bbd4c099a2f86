#include "thicket/framework/simulation_run.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <sstream>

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
  if (!options.resume && !options.overwrite && std::filesystem::exists(options.output_path)) {
    const Settings& output = scene.section("output");
    throw ConfigError(output.location("file"), "output.file",
                      "an output file that does not exist yet (or --overwrite / output.overwrite: true)",
                      "existing file '" + options.output_path + "'");
  }
}
}  // namespace

void check_run_settings(const Settings& scene, const RunOptions& options) { check_output_path(scene, options); }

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
  if (options_.resume) read_checkpoint_file();
  if (length_.steps < 0) check_run_length(run, length_.strain, *physics_);
}

std::string checkpoint_path_of(const std::string& output_path) {
  std::filesystem::path path(output_path);
  if (path.extension() == ".h5") path.replace_extension();
  return path.string() + ".checkpoint.h5";
}

void SimulationRun::read_checkpoint_file() {
  const std::string& output = options_.output_path;
  const std::string path = checkpoint_path_of(output);
  if (!std::filesystem::exists(output)) {
    throw std::runtime_error("cannot resume " + output + ": no such file (--resume continues the run that wrote it)");
  }
  {
    const Hdf5Input existing(output);
    const std::string status = existing.attribute_text("/", "status");
    if (status == "complete") throw std::runtime_error("cannot resume " + output + ": its run is complete");
    // Its rule would not stop it again: resumed, it would average the state the scene refused.
    if (status.rfind("stopped", 0) == 0) {
      throw std::runtime_error("cannot resume " + output + ": its scene's rule ended it (" + status + ")");
    }
  }
  if (!std::filesystem::exists(path)) {
    throw std::runtime_error("cannot resume " + output + ": it has no checkpoint " + path +
                             " (a run writes one when it is stopped and every --checkpoint-seconds; a run killed "
                             "before its first checkpoint has to start again)");
  }
  checkpoint_ = std::make_unique<Hdf5Input>(path);
  if (checkpoint_->attribute_text("/", "format") != "thicket-checkpoint") {
    throw std::runtime_error(path + ": is not a thicket checkpoint");
  }
  const std::string stored = checkpoint_->read_text("/scene");
  if (stored != scene_.resolved_yaml) {
    // The first line that differs says what changed (a --set, an edited scene, another version's defaults).
    std::istringstream a(stored);
    std::istringstream b(scene_.resolved_yaml);
    std::string line_a;
    std::string line_b;
    int line = 0;
    for (;;) {
      ++line;
      const bool more_a = static_cast<bool>(std::getline(a, line_a));
      const bool more_b = static_cast<bool>(std::getline(b, line_b));
      if (!more_a && !more_b) break;
      if (line_a != line_b || more_a != more_b) break;
    }
    throw std::runtime_error("cannot resume " + output + ": its checkpoint ran another scene (resolved scene line " +
                             std::to_string(line) + ": checkpoint '" + line_a + "', now '" + line_b +
                             "'); resume with the same scene and --set options");
  }
  if (static_cast<std::uint64_t>(checkpoint_->read_integers("/seed").at(0)) != seed_) {
    throw std::runtime_error("cannot resume " + output + ": its checkpoint has another seed");
  }
  physics_->read_checkpoint(StateReader(*checkpoint_, "/physics"));
}

// Writes the run's checkpoints: when an interval has passed since the last, and when asked.
class SimulationRun::Checkpoints {
 public:
  Checkpoints(const SimulationRun& run, const Hdf5Output& output, double wall_seconds_before)
      : run_(run), output_(output), path_(checkpoint_path_of(run.options_.output_path)),
        wall_before_(wall_seconds_before), started_(std::chrono::steady_clock::now()), last_(started_),
        last_strain_(run.physics_->clock().strain) {}

  // Empty when the run can write checkpoints, else why not.
  [[nodiscard]] std::string blocker(const Scheduler& scheduler) const {
    std::string why = run_.physics_->not_resumable_because();
    if (why.empty()) why = scheduler.not_resumable_because();
    return why;
  }
  [[nodiscard]] std::string description(const Scheduler& scheduler) const {
    const std::string why = blocker(scheduler);
    if (!why.empty()) return "none: " + why + " (a stopped run cannot be continued)";
    const CheckpointPolicy& policy = run_.options_.checkpoints;
    std::ostringstream text;
    text << path_ << ": when stopped";
    if (policy.wall_seconds > 0.0) text << ", every " << policy.wall_seconds << " s of wall time";
    if (policy.strain > 0.0) text << ", every " << policy.strain << " strain";
    return text.str();
  }
  [[nodiscard]] double wall_seconds() const {
    return wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  }
  [[nodiscard]] bool due(const Clock& clock) const {
    const CheckpointPolicy& policy = run_.options_.checkpoints;
    const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count();
    return (policy.wall_seconds > 0.0 && since >= policy.wall_seconds) ||
           (policy.strain > 0.0 && clock.strain - last_strain_ >= policy.strain);
  }
  void write(const Scheduler& scheduler) {
    Hdf5Output file(path_, Hdf5Output::Mode::staged);
    Sink& root = file.root();
    const Clock& clock = run_.physics_->clock();
    root.set_attribute("format", std::string_view("thicket-checkpoint"));
    root.set_attribute("format_version", std::int64_t{1});
    root.set_attribute("thicket_version", std::string_view(THICKET_VERSION));
    root.set_attribute("git_commit", std::string_view(thicket::git_commit()));
    root.set_attribute("output", std::string_view(run_.options_.output_path));
    root.set_attribute("step", clock.step);
    root.set_attribute("strain", clock.strain);
    write_value(root, "seed", static_cast<std::int64_t>(run_.seed_));
    write_value(root, "wall_seconds", wall_seconds());
    root.write_text("scene", run_.scene_.resolved_yaml);
    run_.physics_->write_checkpoint(root.group("physics"));
    scheduler.write_checkpoint(root.group("scheduler"));
    // How long each series of the output was: a resumed run cuts them back to this.
    std::vector<std::string> names;
    std::vector<std::int64_t> rows;
    for (const SeriesExtent& extent : output_.series_extents("/observers")) {
      names.push_back(extent.dataset);
      rows.push_back(static_cast<std::int64_t>(extent.rows));
    }
    Sink& series = root.group("output_series");
    write_names(series, "datasets", names);
    series.write("rows", std::span<const std::int64_t>(rows), {rows.size()});
    file.commit();
    last_ = std::chrono::steady_clock::now();
    last_strain_ = clock.strain;
  }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  const SimulationRun& run_;
  const Hdf5Output& output_;
  std::string path_;
  double wall_before_;
  std::chrono::steady_clock::time_point started_;
  std::chrono::steady_clock::time_point last_;
  double last_strain_;
};

namespace {

std::vector<SeriesExtent> recorded_series(const Hdf5Input& checkpoint) {
  const StateReader series(checkpoint, "/output_series");
  const std::vector<std::string> names = series.names("datasets");
  const std::vector<std::int64_t> rows = series.integers("rows");
  if (names.size() != rows.size()) throw std::runtime_error(checkpoint.path() + ": /output_series disagrees with itself");
  std::vector<SeriesExtent> extents;
  for (std::size_t k = 0; k < names.size(); ++k) extents.push_back({names[k], static_cast<std::uint64_t>(rows[k])});
  return extents;
}

std::string signal_name(int signal_number) {
  switch (signal_number) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(signal_number);
  }
}

}  // namespace

SimulationRun::~SimulationRun() = default;

double SimulationRun::end_strain() const {
  if (length_.steps < 0) return length_.strain;
  return static_cast<double>(length_.steps) * physics_->timestep() * physics_->shear_rate();
}

RunReport SimulationRun::execute(ProgressReporter* progress) {
  Hdf5Output output(options_.output_path, options_.resume      ? Hdf5Output::Mode::resume
                                          : options_.overwrite ? Hdf5Output::Mode::overwrite
                                                               : Hdf5Output::Mode::create_new);
  if (options_.resume) {
    output.restore_series_extents("/observers", recorded_series(*checkpoint_));
  } else {
    // A checkpoint beside a file this run has just replaced belongs to the old run: it must not
    // continue the new one.
    std::error_code ignored;
    std::filesystem::remove(checkpoint_path_of(options_.output_path), ignored);
  }
  Sink& root = output.root();
  RunReport report;
  RunOutcome& outcome = report.outcome;
  const double wall_before = options_.resume ? StateReader(*checkpoint_, "/").real("wall_seconds") : 0.0;
  Scheduler scheduler(*physics_, std::move(observers_), root.group("observers"), [&output] { output.flush(); });
  Checkpoints checkpoints(*this, output, wall_before);
  try {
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
    info.model = physics_->model();
    info.particle_count = physics_->particle_count();
    info.timestep = physics_->timestep();
    info.seed = seed_;
    scheduler.begin(info);
    if (options_.resume) scheduler.read_checkpoint(StateReader(*checkpoint_, "/scheduler"));
    root.set_attribute("checkpoints", std::string_view(checkpoints.description(scheduler)));
    output.flush();
  } catch (const std::exception& error) {
    outcome.failure = std::string("writing the output failed: ") + error.what();
    outcome.write_failed = true;
  }
  const bool header_written = !outcome.write_failed;
  if (!header_written && !options_.resume) {
    // A file holding part of a header only would make the next run ask for --overwrite.
    output.discard();
    outcome.failure += " (" + options_.output_path + " was removed: it held nothing yet)";
  }

  const bool resumable = checkpoints.blocker(scheduler).empty();
  if (!outcome.write_failed) {
    RunControl control;
    control.stop = options_.stop;
    if (resumable) {
      control.after_chunk = [&](const Clock& clock) {
        if (checkpoints.due(clock)) checkpoints.write(scheduler);
      };
    }
    outcome = scheduler.run(length_, progress, control);
  }
  // A stopped run keeps what it needs to continue, taken before end_run adds its averages.
  if (outcome.stop_signal != 0 && resumable) {
    try {
      checkpoints.write(scheduler);
      report.checkpoint = checkpoints.path();
    } catch (const std::exception& error) {
      outcome.failure = std::string("stopped by ") + signal_name(outcome.stop_signal) +
                        ", and writing its checkpoint failed: " + error.what();
      outcome.write_failed = true;
    }
  }
  outcome.wall_seconds = checkpoints.wall_seconds();

  // Where the file still takes a write, it says why the run ends here.
  const auto mark_failed = [&] {
    try {
      root.set_attribute("status", std::string_view("failed: " + outcome.failure));
      output.flush();
    } catch (const std::exception&) {
    }
  };
  if (header_written) {
    try {
      std::string status;
      if (!outcome.write_failed) scheduler.finish(report.summary);
      if (outcome.write_failed) {
        status = "failed: " + outcome.failure;
      } else if (outcome.completed) {
        physics_->write_state(root.group("final"));
        status = "complete";
      } else if (!outcome.stopped_by_scene.empty()) {
        // A sound state, where the scene chose to end: a later run may start from it.
        physics_->write_state(root.group("final"));
        status = "stopped: " + outcome.stopped_by_scene;
      } else if (outcome.stop_signal != 0) {
        std::ostringstream text;
        text << "interrupted: " << signal_name(outcome.stop_signal) << " at step " << outcome.final_clock.step
             << " (strain " << outcome.final_clock.strain << ")";
        text << (report.checkpoint.empty() ? "; no checkpoint (" + checkpoints.blocker(scheduler) + ")"
                                           : "; continue it with --resume from " + report.checkpoint);
        status = text.str();
      } else {
        // The state at the failure is kept for diagnosis, but not as /final/: a later run must not
        // start from a blown-up configuration by accident.
        physics_->write_state(root.group("failed_state"));
        status = "failed: " + outcome.failure;
      }
      // The facts again as they stand at the end (a step or stiffness that changed on the way).
      Sink& facts = root.group("facts");
      for (const auto& [key, value] : physics_->facts()) facts.set_attribute(key, std::string_view(value));
      for (const auto& [key, value] : physics_->figures()) facts.set_attribute(key, value);
      root.set_attribute("status", std::string_view(status));
      output.flush();
    } catch (const std::exception& error) {
      if (!outcome.write_failed) {
        outcome.failure = std::string("writing the output failed: ") + error.what();
        outcome.write_failed = true;
        outcome.completed = false;
      }
      mark_failed();
    }
  } else if (options_.resume) {
    mark_failed();  // the resumed file is the old run's: it must not go on saying `interrupted`
  }
  if ((outcome.completed || !outcome.stopped_by_scene.empty()) && !outcome.write_failed) {
    // The run no longer needs it, and a stale checkpoint must not continue a finished run.
    std::error_code ignored;
    std::filesystem::remove(checkpoints.path(), ignored);
  }

  Summary& summary = report.summary;
  const auto steps = outcome.final_clock.step;
  const auto particles = static_cast<double>(physics_->particle_count());
  const std::string run_status = outcome.write_failed    ? "failed"
                                 : outcome.completed     ? "complete"
                                 : outcome.stop_signal   ? "interrupted"
                                 : !outcome.stopped_by_scene.empty() ? "stopped"
                                                         : "failed";
  summary.set("run.status", run_status);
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
  if (outcome.stop_signal != 0) summary.set("run.stopped_by", signal_name(outcome.stop_signal));
  if (!report.checkpoint.empty()) summary.set("run.checkpoint", report.checkpoint);
  if (!outcome.completed && !outcome.failure.empty()) summary.set("run.failure", outcome.failure);
  if (!outcome.stopped_by_scene.empty()) summary.set("run.stopped_because", outcome.stopped_by_scene);
  return report;
}

}  // namespace thicket
