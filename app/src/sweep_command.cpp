#include "thicket/app/sweep_command.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <stdexcept>

#include <boost/program_options.hpp>
#include <yaml-cpp/yaml.h>

#include "thicket/app/command_line.hpp"
#include "thicket/app/option_parsing.hpp"
#include "thicket/app/scene_setup.hpp"
#include "thicket/app/stop_signals.hpp"
#include "thicket/framework/hdf5_output.hpp"
#include "thicket/framework/simulation_run.hpp"
#include "thicket/framework/sweep_plan.hpp"

extern char** environ;

namespace thicket::app {
namespace po = boost::program_options;
namespace fs = std::filesystem;
namespace {

// This process's share of the points under an MPI launcher. The points never talk to each
// other, so thicket links no MPI library: it reads the rank and size that mpirun gives each
// process (Open MPI's OMPI_COMM_WORLD_*, or PMI_* of MPICH and Slurm-style launchers).
struct LaunchShare {
  int rank = 0;
  int size = 1;
};

LaunchShare launch_share() {
  for (const auto& [rank_name, size_name] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                                             std::pair{"PMI_RANK", "PMI_SIZE"}}) {
    const char* rank = std::getenv(rank_name);
    const char* size = std::getenv(size_name);
    if (rank != nullptr && size != nullptr) {
      LaunchShare share{std::atoi(rank), std::atoi(size)};
      if (share.size >= 1 && share.rank >= 0 && share.rank < share.size) return share;
    }
  }
  return {};
}

struct PointFiles {
  std::string output;
  std::string summary;
  std::string log;
  std::string refusal;  // why the point's run refused its scene, when it did (no output then)
};

PointFiles files_of(const SweepPlan& plan, const SweepPoint& point) {
  const fs::path folder(plan.output_dir);
  return {(folder / (point.name + ".h5")).string(), (folder / (point.name + ".summary.yaml")).string(),
          (folder / (point.name + ".log")).string(), (folder / (point.name + ".refused")).string()};
}

// A run that refuses its scene (what only the physics finds: a packing the generator cannot
// make) exits before its output exists, so its file cannot say so. Its message (the first line
// of its log) is kept in the point's .refused file, which every writer of the index reads.
void record_point_outcome(const PointFiles& files, int wait_status) {
  std::error_code ignored;
  if (!WIFEXITED(wait_status) || WEXITSTATUS(wait_status) == 0 || fs::exists(files.output, ignored)) return;
  std::ifstream log(files.log);
  std::string message;
  std::getline(log, message);
  if (message.empty()) message = "the run exited with code " + std::to_string(WEXITSTATUS(wait_status));
  std::ofstream(files.refusal) << "failed: " << message << " (before its output existed; log: "
                               << fs::path(files.log).filename().string() << ")\n";
}

// How a point stands, from its own files: only a file whose status says complete, with its
// summary beside it and the point's resolved scene as its /scene, counts as done; anything else
// (absent, killed mid-run, unreadable, run with another scene) is redone, except a point its
// own scene stopped (`stopped: ...`), which would stop there again (point_is_final).
std::string point_status(const PointFiles& files, const std::string& scene) {
  if (!fs::exists(files.output)) {
    std::ifstream refusal(files.refusal);
    std::string status;
    return std::getline(refusal, status) && !status.empty() ? status : "pending";
  }
  try {
    const Hdf5Input input(files.output);
    std::string status = input.attribute_text("/", "status");
    if (status == "complete") {
      if (!fs::exists(files.summary)) return "incomplete (no summary)";
      // A file from before the sweep file or the base scene was edited is not this point.
      if (input.read_text("scene") != scene) return "stale (it ran another scene than this point's)";
      return "complete";
    }
    if (status.rfind("failed", 0) == 0) return status;
    if (status.rfind("stopped", 0) == 0) {
      if (!fs::exists(files.summary)) return "incomplete (" + status + ", no summary)";
      if (input.read_text("scene") != scene) return "stale (it ran another scene than this point's)";
      return status;
    }
    return "incomplete (" + status + ")";
  } catch (const std::exception&) {
    return "incomplete (unreadable: being written, or killed)";
  }
}

// Nothing left to run: complete, or ended by its own scene's rule (the same scene, run again,
// ends there again; docs/sweeps.md).
bool point_is_final(const std::string& status) { return status == "complete" || status.rfind("stopped:", 0) == 0; }

// index.yaml, rewritten whole under a lock by whoever finishes a point: each writer reads every
// point's status from its files inside the lock, so the last writer's view is complete.
void write_index(const SweepPlan& plan, const std::vector<std::string>& scenes) {
  const fs::path folder(plan.output_dir);
  const std::string lock_path = (folder / "index.lock").string();
  const int lock = ::open(lock_path.c_str(), O_CREAT | O_RDWR, 0644);
  if (lock < 0) throw std::runtime_error("cannot open " + lock_path);
  ::flock(lock, LOCK_EX);
  YAML::Emitter index;
  index << YAML::BeginMap;
  index << YAML::Key << "sweep" << YAML::Value << fs::absolute(plan.file).string();
  index << YAML::Key << "base" << YAML::Value << fs::absolute(plan.base_scene).string();
  index << YAML::Key << "keys" << YAML::Value << YAML::Flow << plan.keys;
  index << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  for (std::size_t k = 0; k < plan.points.size(); ++k) {
    const SweepPoint& point = plan.points[k];
    const PointFiles files = files_of(plan, point);
    index << YAML::BeginMap;
    index << YAML::Key << "name" << YAML::Value << point.name;
    index << YAML::Key << "output" << YAML::Value << fs::path(files.output).filename().string();
    index << YAML::Key << "summary" << YAML::Value << fs::path(files.summary).filename().string();
    index << YAML::Key << "status" << YAML::Value << point_status(files, scenes[k]);
    index << YAML::Key << "set" << YAML::Value << YAML::Flow << YAML::BeginMap;
    for (const SceneOverride& override_ : point.overrides) {
      index << YAML::Key << override_.key_path << YAML::Value << YAML::Load(override_.value);
    }
    index << YAML::EndMap << YAML::EndMap;
  }
  index << YAML::EndSeq << YAML::EndMap;
  const fs::path temporary = folder / ("index.yaml." + std::to_string(::getpid()));
  {
    std::ofstream file(temporary);
    file << index.c_str() << "\n";
  }
  fs::rename(temporary, folder / "index.yaml");
  ::flock(lock, LOCK_UN);
  ::close(lock);
}

// Every point's scene, loaded as `thicket run` would load it, before anything runs; the
// resolved scenes, in point order (what each point's output must hold as /scene).
std::vector<std::string> resolved_scenes(const SweepPlan& plan) {
  std::vector<std::string> scenes;
  for (const SweepPoint& point : plan.points) {
    PluginLibraries plugins;
    Registry registry;
    register_builtins(registry);
    try {
      load_plugins(plan.base_scene, point.overrides, plugins, registry);
      scenes.push_back(load_scene(plan.base_scene, point.overrides, registry).resolved_yaml);
    } catch (const ConfigError& error) {
      // Name the point and, when the grid wrote the faulty key, where the sweep file says so.
      for (std::size_t k = 0; k < point.where.size(); ++k) {
        const std::string& key = point.grid_keys[k];
        if (error.key_path() == key || error.key_path().rfind(key + ".", 0) == 0 ||
            key.rfind(error.key_path() + ".", 0) == 0) {
          throw ConfigError(point.where[k], "grid." + key, error.expected(),
                            error.got() + " (" + point.name + ", in " + plan.base_scene + ")");
        }
      }
      throw ConfigError(error.where(), error.key_path(), error.expected(), error.got() + " (" + point.name + ")");
    }
  }
  return scenes;
}

// The lock that makes one process at a time run a point: `<point>.lock` in the output folder,
// taken by the sweep and handed to the point's `thicket run`, which holds it as long as it lives
// (also after the sweep that started it was killed). -1 when another process holds it.
int lock_point(const SweepPlan& plan, const SweepPoint& point) {
  const std::string path = (fs::path(plan.output_dir) / (point.name + ".lock")).string();
  const int lock = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (lock < 0) throw std::runtime_error("cannot open " + path);
  if (::flock(lock, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock);
    return -1;
  }
  return lock;
}

// A point left half-done with a checkpoint of this very scene continues from it; anything else
// starts again.
bool resumable_point(const PointFiles& files, const std::string& scene) {
  const std::string checkpoint = checkpoint_path_of(files.output);
  if (!fs::exists(checkpoint) || !fs::exists(files.output)) return false;
  try {
    return Hdf5Input(checkpoint).read_text("scene") == scene;
  } catch (const std::exception&) {
    return false;
  }
}

// `thicket run` of one point in a child process, its output going to the point's log. The child
// holds the point's lock (as its file descriptor 3) and stops, keeping a checkpoint, when the
// sweep dies (THICKET_STOP_WITH_PARENT).
pid_t start_point(const SweepPlan& plan, const SweepPoint& point, const std::string& scene, const std::string& self,
                  int lock) {
  const PointFiles files = files_of(plan, point);
  const bool resume = resumable_point(files, scene);
  std::vector<std::string> arguments{"thicket", "run", plan.base_scene, "-o", files.output,
                                     resume ? "--resume" : "--overwrite", "--quiet", "--summary", files.summary};
  for (const SceneOverride& override_ : point.overrides) {
    arguments.push_back("--set");
    arguments.push_back(override_.key_path + "=" + override_.value);
  }
  std::vector<char*> argv;
  for (std::string& argument : arguments) argv.push_back(argument.data());
  argv.push_back(nullptr);
  std::vector<std::string> environment{std::string(stop_with_parent_variable) + "=" + std::to_string(::getpid())};
  for (char** entry = environ; *entry != nullptr; ++entry) {
    if (std::string_view(*entry).rfind(stop_with_parent_variable, 0) != 0) environment.emplace_back(*entry);
  }
  std::vector<char*> envp;
  for (std::string& entry : environment) envp.push_back(entry.data());
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // A resumed point's log continues the first part's.
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, files.log.c_str(),
                                   O_WRONLY | O_CREAT | (resume ? O_APPEND : O_TRUNC), 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // dup2 clears close-on-exec on the copy: the child, and only it, inherits the lock.
  posix_spawn_file_actions_adddup2(&actions, lock, 3);
  // Its own process group: a Ctrl-C at the terminal reaches the sweep alone, which stops each
  // point once (a second signal would kill a point before its checkpoint is written).
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attributes, 0);
  pid_t child = 0;
  const int failed = posix_spawn(&child, self.c_str(), &actions, &attributes, argv.data(), envp.data());
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (failed != 0) throw std::runtime_error("cannot start " + self + " for " + point.name);
  return child;
}

}  // namespace

int sweep_command(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err) {
  po::options_description options("thicket sweep options");
  int jobs = 1;
  options.add_options()("help,h", "show this help")(
      "jobs,j", po::value(&jobs)->default_value(1), "points run at once by this process (each one thread)")(
      "check", "check every point's scene, print the number of points and stop: nothing is run or written");
  std::string sweep_file;
  const po::variables_map vm = parse_with_positional(arguments, options, sweep_file);
  if (vm.count("help") != 0u) {
    out << options << "\n";
    return exit_ok;
  }
  if (sweep_file.empty()) {
    err << "thicket sweep: missing SWEEP.yaml\n";
    return exit_bad_input;
  }
  if (jobs < 1) {
    err << "thicket sweep: --jobs must be at least 1, got " << jobs << "\n";
    return exit_bad_input;
  }

  // Every point is checked before any runs: a mistake anywhere in the grid stops the sweep here.
  const SweepPlan plan = read_sweep_plan(sweep_file);
  const std::vector<std::string> scenes = resolved_scenes(plan);
  if (vm.count("check") != 0u) {
    out << "thicket sweep: " << plan.points.size() << " points, every scene valid; output would go to "
        << plan.output_dir << "\n";
    return exit_ok;
  }
  std::error_code folder_error;
  fs::create_directories(plan.output_dir, folder_error);
  if (folder_error) {
    err << "thicket sweep: cannot make the output folder " << plan.output_dir << " (output: in " << sweep_file
        << "): " << folder_error.message() << "\n";
    return exit_bad_input;
  }
  const LaunchShare share = launch_share();
  const std::string self = fs::read_symlink("/proc/self/exe").string();

  std::vector<std::size_t> to_run;  // indices into plan.points
  std::size_t already = 0;
  for (std::size_t k = 0; k < plan.points.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(share.size)) != share.rank) continue;
    if (point_is_final(point_status(files_of(plan, plan.points[k]), scenes[k]))) {
      ++already;
    } else {
      to_run.push_back(k);
    }
  }
  write_index(plan, scenes);
  out << "thicket sweep: " << plan.points.size() << " points in " << plan.output_dir;
  if (share.size > 1) out << "; rank " << share.rank << " of " << share.size;
  out << ": " << already << " already done, " << to_run.size() << " to run, " << jobs << " at a time\n";
  out.flush();

  // A stopped sweep stops its points (each keeps a checkpoint), waits for them and exits 128 + signal.
  StopRequest stop;
  const StopOnSignals stop_on_signals(stop);
  std::map<pid_t, std::size_t> running;
  std::deque<std::size_t> queue(to_run.begin(), to_run.end());
  std::size_t failures = 0;
  std::size_t stopped_by_scene = 0;  // final, but not complete: their scene's rule ended them
  bool stopping = false;
  while (!running.empty() || (!queue.empty() && !stopping)) {
    if (stop.requested() && !stopping) {
      stopping = true;
      out << "thicket sweep: stopping (signal " << stop.signal_number() << "): the " << running.size()
          << " running points keep a checkpoint and continue at the next sweep\n";
      out.flush();
      for (const auto& [child, k] : running) ::kill(child, SIGTERM);
    }
    // Start what the jobs allow; a point another process holds waits at the back of the queue.
    std::size_t busy_in_a_row = 0;
    while (!stopping && !queue.empty() && running.size() < static_cast<std::size_t>(jobs) &&
           busy_in_a_row < queue.size()) {
      const std::size_t k = queue.front();
      queue.pop_front();
      const int lock = lock_point(plan, plan.points[k]);
      if (lock < 0) {
        queue.push_back(k);
        ++busy_in_a_row;
        continue;
      }
      busy_in_a_row = 0;
      // Another process may have finished it while it waited.
      if (point_is_final(point_status(files_of(plan, plan.points[k]), scenes[k]))) {
        ::close(lock);
        continue;
      }
      std::error_code ignored;
      fs::remove(files_of(plan, plan.points[k]).refusal, ignored);  // an earlier refusal is redone too
      running.emplace(start_point(plan, plan.points[k], scenes[k], self, lock), k);
      ::close(lock);  // the child's copy holds it now
    }
    if (running.empty()) {
      if (queue.empty() || stopping) break;
      // Every point left is run by another process (a second sweep on this folder): look again.
      ::sleep(1);
      continue;
    }
    int status = 0;
    const pid_t done = ::waitpid(-1, &status, 0);
    if (done < 0) {
      if (errno == EINTR) continue;  // a signal: the loop's top handles a stop
      break;
    }
    const auto found = running.find(done);
    if (found == running.end()) continue;
    const std::size_t k = found->second;
    const SweepPoint& point = plan.points[k];
    running.erase(found);
    record_point_outcome(files_of(plan, point), status);
    const std::string outcome = point_status(files_of(plan, point), scenes[k]);
    if (outcome.rfind("stopped:", 0) == 0) {
      ++stopped_by_scene;
    } else if (outcome != "complete") {
      ++failures;
    }
    out << "thicket sweep: " << point.name << ": " << outcome << "\n";
    out.flush();
    write_index(plan, scenes);
  }
  write_index(plan, scenes);
  if (stopping) {
    out << "thicket sweep: stopped; run the same command again to continue (index: "
        << (fs::path(plan.output_dir) / "index.yaml").string() << ")\n";
    return exit_interrupted_base + stop.signal_number();
  }
  out << "thicket sweep: done here; " << failures << " of " << to_run.size() << " run by this process did not complete";
  if (stopped_by_scene > 0) out << ", " << stopped_by_scene << " ended by their scene's rule (stopped: the index says why)";
  out << " (index: " << (fs::path(plan.output_dir) / "index.yaml").string() << ")\n";
  return failures == 0 ? exit_ok : exit_run_failed;
}

}  // namespace thicket::app
