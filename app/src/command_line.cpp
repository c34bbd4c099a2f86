#include "thicket/app/command_line.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>

#include <boost/program_options.hpp>

#include "thicket/app/command_failure.hpp"
#include "thicket/app/fit_command.hpp"
#include "thicket/app/graph_command.hpp"
#include "thicket/app/option_parsing.hpp"
#include "thicket/app/output_files.hpp"
#include "thicket/app/progress_bar.hpp"
#include "thicket/app/scene_setup.hpp"
#include "thicket/app/stop_signals.hpp"
#include "thicket/app/sweep_command.hpp"
#include "thicket/framework/component_docs.hpp"
#include "thicket/framework/config_error.hpp"
#include "thicket/framework/plugin_loader.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/framework/simulation_run.hpp"
#include "thicket/framework/version.hpp"
#include "thicket/observers/builtin_observers.hpp"
#include "thicket/physics/components.hpp"

namespace thicket::app {
namespace po = boost::program_options;
namespace {

constexpr const char* usage_text =
    "thicket: discrete-element simulations of sheared dense suspensions\n"
    "\n"
    "usage:\n"
    "  thicket run SCENE.yaml [-o OUT.h5] [--set key.path=value ...] [--summary FILE.yaml]\n"
    "                         [--overwrite | --resume] [--checkpoint-seconds S] [--quiet]\n"
    "  thicket validate SCENE.yaml [--set key.path=value ...]\n"
    "  thicket list [--markdown] [--plugin LIB.so ...]\n"
    "  thicket graph OUT.h5 [--snapshot K|last] (--format graphml|dot -o FILE | --stats [--subnetwork S])\n"
    "  thicket fit KIND DATA.csv [options]   (kinds: thicket fit --help)\n"
    "  thicket sweep SWEEP.yaml [--jobs N]   (or: mpirun -np K thicket sweep SWEEP.yaml)\n"
    "  thicket --help | --version\n"
    "\n"
    "  run        run the scene; writes one HDF5 file (layout: docs/output-format.md)\n"
    "  validate   check the scene and print what it would run, without running it\n"
    "  list       every scene key, force term, observer and trigger, with types, defaults,\n"
    "             bounds and docs (--markdown: docs/config-reference.md)\n"
    "  graph      export a stored contact network of a finished run, or print its analyses\n"
    "  fit        fit one of the paper's relations (Eqs. 1-4) to a CSV file; YAML out (docs/fits.md)\n"
    "  sweep      run a grid of scenes from a base scene, one HDF5 file per point and an index;\n"
    "             points already complete (or stopped by their own scene) are skipped (docs/sweeps.md)\n";

std::string default_output_path(const Scene& scene, const std::string& command_line_output) {
  if (!command_line_output.empty()) return command_line_output;
  const std::string configured = scene.root.section("output").text("file");
  if (!configured.empty()) return configured;
  return std::filesystem::path(scene.file).stem().string() + ".h5";
}

std::string format_number(double value) {
  std::ostringstream text;
  text << std::setprecision(4) << value;
  return text.str();
}

void print_run_summary(std::ostream& out, const RunReport& report, const std::string& output_path) {
  const Summary& summary = report.summary;
  const auto& entries = summary.entries();
  auto real = [&](const std::string& key) -> double {
    constexpr double missing = std::numeric_limits<double>::quiet_NaN();
    const auto it = entries.find(key);
    if (it == entries.end()) return missing;
    if (const auto* d = std::get_if<double>(&it->second)) return *d;
    if (const auto* i = std::get_if<std::int64_t>(&it->second)) return static_cast<double>(*i);
    return missing;
  };
  out << "thicket: " << (report.outcome.completed ? "completed " : "STOPPED after ")
      << static_cast<long long>(real("run.steps")) << " steps (strain " << format_number(real("run.final_strain"))
      << ", dt " << format_number(real("run.dt")) << ") of " << static_cast<long long>(real("run.particles"))
      << " particles in " << format_number(real("run.wall_seconds")) << " s ("
      << format_number(real("run.particle_steps_per_second")) << " particle-steps/s)\n";
  for (const auto& [key, value] : entries) {
    // The console shows the scalar figures; tensor components (rheology.stress_contact.xy) are
    // in the --summary file and the HDF5 output.
    if (std::count(key.begin(), key.end(), '.') > 1) continue;
    if (const auto* mean = std::get_if<Summary::Mean>(&value)) {
      out << "  " << std::left << std::setw(36) << key << " " << format_number(mean->mean) << " +- "
          << format_number(mean->stderr_) << "  (" << mean->samples << " samples)\n";
    }
  }
  out << "output: " << std::filesystem::absolute(output_path).string() << "\n";
}

int command_run(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err, bool validate_only) {
  po::options_description options(validate_only ? "thicket validate options" : "thicket run options");
  std::vector<std::string> sets;
  std::string output;
  std::string summary_file;
  CheckpointPolicy checkpoints;
  options.add_options()("help,h", "show this help")(
      "set", po::value(&sets)->composing(), "override a scene key: --set forces.contact.stiffness=2e4");
  if (!validate_only) {
    options.add_options()("output,o", po::value(&output), "output HDF5 file (default: output.file, or SCENE.h5)")(
        "summary", po::value(&summary_file), "write the run's figures as YAML to this file")(
        "overwrite", "replace an existing output file")(
        "resume", "continue the run OUT.h5 holds from its checkpoint (same scene and --set options)")(
        "checkpoint-seconds", po::value(&checkpoints.wall_seconds)->default_value(checkpoints.wall_seconds),
        "write a checkpoint (OUT.checkpoint.h5) every S seconds of wall time (0: only when stopped)")(
        "checkpoint-strain", po::value(&checkpoints.strain)->default_value(checkpoints.strain),
        "also write one every X of strain (0: none)")("quiet,q", "no progress output");
  }
  std::string scene_file;
  const po::variables_map vm = parse_with_positional(arguments, options, scene_file);
  if (vm.count("help") != 0u) {
    out << options << "\n";
    return exit_ok;
  }
  if (scene_file.empty()) {
    err << "thicket: missing SCENE.yaml\n" << usage_text;
    return exit_bad_input;
  }

  // Everything that can fail on bad input happens before the output file is touched.
  const std::vector<SceneOverride> overrides = parse_overrides(sets);
  PluginLibraries plugins;  // declared before the registry: plugin code outlives its objects
  Registry registry;
  register_builtins(registry);
  load_plugins(scene_file, overrides, plugins, registry);
  const Scene scene = load_scene(scene_file, overrides, registry);
  const Settings& particles = scene.root.section("particles");
  RunOptions run_options;
  run_options.output_path = default_output_path(scene, output);
  // validate writes nothing, so an existing output file is no reason to refuse the scene.
  run_options.overwrite = validate_only || vm.count("overwrite") != 0u || scene.root.section("output").boolean("overwrite");
  run_options.resume = !validate_only && vm.count("resume") != 0u;
  run_options.checkpoints = checkpoints;
  if (run_options.resume && vm.count("overwrite") != 0u) {
    err << "thicket run: --resume continues the output, --overwrite replaces it: give one\n";
    return exit_bad_input;
  }
  if (!(checkpoints.wall_seconds >= 0.0) || !(checkpoints.strain >= 0.0)) {
    err << "thicket run: --checkpoint-seconds and --checkpoint-strain must be >= 0\n";
    return exit_bad_input;
  }
  if (!validate_only) {
    // No output of a run may be one of its inputs, nor the summary its output; the summary
    // obeys --overwrite as the output file does.
    std::vector<CommandInput> inputs{{scene_file, "the scene"}};
    if (particles.has("from")) inputs.push_back({particles.text("from"), "particles.from"});
    check_writable_output(run_options.output_path, "output", true, inputs);
    // Every run writes its checkpoint beside the output, or removes an old one there.
    check_writable_output(checkpoint_path_of(run_options.output_path), "checkpoint", true, inputs);
    if (!summary_file.empty()) {
      inputs.push_back({run_options.output_path, "the output"});
      // A resumed run replaces the summary its stopped part wrote.
      check_writable_output(summary_file, "summary", run_options.overwrite || run_options.resume, inputs);
    }
  }
  // A stop asked for before the run starts (a sweep's parent already gone) is seen at its first chunk.
  StopRequest stop;
  if (!validate_only) {
    stop_with_parent(stop);
    run_options.stop = &stop;
  }
  // Validation prepares the run exactly as `run` does (physics, packing, observers), so
  // whatever `run` would refuse, `validate` refuses too; it only stops short of the output file.
  const std::string preparing =
      "preparing the run of " + scene_file +
      (particles.has("count") ? " (packing particles.count " + std::to_string(particles.integer("count")) + " spheres)"
                              : "");
  std::optional<SimulationRun> prepared;
  while_doing(preparing, [&] { prepared.emplace(scene, registry, run_options); });
  SimulationRun& run = *prepared;
  if (validate_only) {
    out << scene_file << ": valid\n" << scene.resolved_yaml << "\n";
    for (const auto& [key, value] : run.physics().facts()) out << "# " << key << " = " << value << "\n";
    return exit_ok;
  }
  for (const auto& [key, value] : run.physics().facts()) {
    if (vm.count("quiet") == 0u) err << "thicket: " << key << " = " << value << "\n";
  }

  const bool quiet = vm.count("quiet") != 0u;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  const ProgressStyle style = quiet ? ProgressStyle::none : (terminal ? ProgressStyle::bar : ProgressStyle::lines);
  auto progress = make_progress(style, err, run.end_strain(), run.physics().particle_count());
  const RunReport report = while_doing("running " + scene_file + " into " + run_options.output_path, [&] {
    const StopOnSignals stop_on_signals(stop);
    return run.execute(progress.get());
  });

  bool summary_written = true;
  if (!summary_file.empty()) {
    try {
      write_file_whole(summary_file, report.summary.to_yaml() + "\n");
    } catch (const std::exception& error) {
      err << "thicket: " << error.what() << ": the summary is lost (the run's figures are in "
          << run_options.output_path << ")\n";
      summary_written = false;
    }
  }
  if (report.outcome.stop_signal != 0 && !report.outcome.write_failed) {
    err << "thicket: the run was stopped (signal " << report.outcome.stop_signal << ") at step "
        << report.outcome.final_clock.step << "; " << run_options.output_path << " keeps everything so far";
    if (report.checkpoint.empty()) {
      err << " (no checkpoint: see its 'checkpoints' attribute)\n";
    } else {
      err << "; continue it with the same command and --resume (checkpoint " << report.checkpoint << ")\n";
    }
    if (!quiet) print_run_summary(out, report, run_options.output_path);
    return exit_interrupted_base + report.outcome.stop_signal;
  }
  if (!report.outcome.stopped_by_scene.empty() && !report.outcome.write_failed) {
    err << "thicket: the scene's rule ended the run: " << report.outcome.stopped_by_scene << "\n"
        << "thicket: everything up to it, and the state it ended in (/final/), is in " << run_options.output_path
        << " (status: stopped)\n";
    if (!quiet) print_run_summary(out, report, run_options.output_path);
    return exit_stopped_by_scene;
  }
  if (!report.outcome.completed) {
    err << "thicket: the run stopped: " << report.outcome.failure << "\n";
    if (report.outcome.write_failed && !std::filesystem::exists(run_options.output_path)) {
      // Removed by the run: it held nothing yet (the failure says so).
    } else if (report.outcome.write_failed) {
      err << "thicket: " << run_options.output_path
          << " keeps what its last successful flush wrote (its status says why, where it could still be written)\n";
    } else {
      err << "thicket: everything up to the last event is in " << run_options.output_path
          << " (status attribute says why; the state at the failure is in /failed_state/)\n";
    }
    if (!quiet) print_run_summary(out, report, run_options.output_path);
    return exit_run_failed;
  }
  if (!quiet) print_run_summary(out, report, run_options.output_path);
  return summary_written ? exit_ok : exit_run_failed;
}

int command_list(const std::vector<std::string>& arguments, std::ostream& out) {
  po::options_description options("thicket list options");
  std::vector<std::string> plugin_paths;
  options.add_options()("help,h", "show this help")("markdown", "print docs/config-reference.md")(
      "plugin", po::value(&plugin_paths)->composing(), "also list the components of this plugin");
  po::variables_map vm;
  po::store(po::command_line_parser(arguments).options(options).run(), vm);
  po::notify(vm);
  if (vm.count("help") != 0u) {
    out << options << "\n";
    return exit_ok;
  }
  PluginLibraries plugins;
  Registry registry;
  register_builtins(registry);
  for (const std::string& path : plugin_paths) plugins.load(path, registry);
  out << (vm.count("markdown") != 0u ? format_config_reference_markdown(registry) : format_component_list(registry));
  return exit_ok;
}

// `thicket run scene.yaml -o out.h5`, as typed: what the last-resort messages say was running.
std::string command_text(const std::vector<std::string>& arguments) {
  std::string text = "thicket";
  for (const std::string& argument : arguments) text += " " + argument;
  return "`" + text + "`";
}

}  // namespace

int run_command_line(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  try {
    if (arguments.empty() || arguments[0] == "--help" || arguments[0] == "-h" || arguments[0] == "help") {
      out << usage_text;
      return arguments.empty() ? exit_bad_input : exit_ok;
    }
    if (arguments[0] == "--version" || arguments[0] == "-V") {
      out << "thicket " << THICKET_VERSION << " (git " << thicket::git_commit() << ", plugin ABI "
          << THICKET_PLUGIN_ABI << ")\n";
      return exit_ok;
    }
    const std::string& command = arguments[0];
    const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
    if (command == "run") return command_run(rest, out, err, false);
    if (command == "validate") return command_run(rest, out, err, true);
    if (command == "list") return command_list(rest, out);
    if (command == "graph") return graph_command(rest, out, err);
    if (command == "fit") return fit_command(rest, out, err);
    if (command == "sweep") return sweep_command(rest, out, err);
    err << "thicket: unknown command '" << command << "'\n" << usage_text;
    return exit_bad_input;
  } catch (const ConfigError& error) {
    err << error.what() << "\n";
    return exit_bad_input;
  } catch (const po::error& error) {
    err << "thicket: " << error.what() << "\n" << usage_text;
    return exit_bad_input;
  } catch (const CommandFailure& failure) {
    err << "thicket " << arguments[0] << ": " << failure.what() << "\n";
    return exit_bad_input;
  } catch (const std::bad_alloc&) {
    // The last resort: no step said what it was doing, so the whole command line is named.
    err << "thicket " << arguments[0] << ": not enough memory for " << command_text(arguments) << "\n";
    return exit_bad_input;
  } catch (const std::logic_error& error) {
    err << "thicket " << arguments[0] << ": internal error in " << command_text(arguments) << ": " << error.what()
        << " (please report it with the input)\n";
    return exit_bad_input;
  } catch (const std::exception& error) {
    // The commands' own messages (an output that exists, an unreadable file) name their files.
    err << "thicket " << arguments[0] << ": " << error.what() << "\n";
    return exit_bad_input;
  }
}

}  // namespace thicket::app
