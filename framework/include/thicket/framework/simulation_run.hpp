#pragma once
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "thicket/framework/physics_module.hpp"
#include "thicket/framework/progress.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/framework/scheduler.hpp"
#include "thicket/framework/summary.hpp"
#include "thicket/framework/hdf5_output.hpp"
#include "thicket/framework/stop_request.hpp"

namespace thicket {

// When a run writes a checkpoint (docs/output-format.md, "Checkpoints"): after the chunk that
// passes either interval since the last one, and always when it is stopped. 0 turns an interval off.
struct CheckpointPolicy {
  double wall_seconds = 600.0;
  double strain = 0.0;
};

struct RunOptions {
  std::string output_path;  // resolved by the caller (-o, output.file, or <scene stem>.h5)
  bool overwrite = false;
  // Continue the run output_path holds from its checkpoint (checkpoint_path_of(output_path)).
  bool resume = false;
  CheckpointPolicy checkpoints;
  const StopRequest* stop = nullptr;  // checked between chunks; null: the run cannot be stopped
};

// Where the checkpoint of the run writing `output_path` lives: beside it, OUT.checkpoint.h5.
[[nodiscard]] std::string checkpoint_path_of(const std::string& output_path);

struct RunReport {
  RunOutcome outcome;
  Summary summary;
  std::string checkpoint;  // the checkpoint left for --resume (a stopped run); empty if none
};

// The trigger an observer entry of the scene asks for: (every | at) and after its warm-up.
[[nodiscard]] TriggerPtr observer_trigger(const Settings& entry);

// Checks what the run's options decide about the scene: the output file may be written. (What a
// strain-based trigger or run length needs of the model, the physics' scene check decides: the
// DEM's check_dem_scene refuses them without flow.)
void check_run_settings(const Settings& scene, const RunOptions& options);

// One run of a validated scene. Construction does all the preparation that can fail on bad
// input (building the physics, the packing and the observers); only execute() creates the
// output file, so a scene that fails here leaves nothing behind. With options.resume, the
// construction also reads the checkpoint (refusing one of another scene), and execute()
// continues the existing output from it.
class SimulationRun {
 public:
  SimulationRun(const Scene& scene, const Registry& registry, RunOptions options);
  ~SimulationRun();

  [[nodiscard]] const PhysicsModule& physics() const { return *physics_; }
  [[nodiscard]] std::size_t observer_count() const { return observers_.size(); }
  [[nodiscard]] RunLength length() const { return length_; }
  [[nodiscard]] double end_strain() const;

  RunReport execute(ProgressReporter* progress);

 private:
  class Checkpoints;
  void read_checkpoint_file();

  const Scene& scene_;
  RunOptions options_;
  std::unique_ptr<PhysicsModule> physics_;
  std::vector<ScheduledObserver> observers_;
  RunLength length_;
  std::uint64_t seed_ = 0;
  std::unique_ptr<Hdf5Input> checkpoint_;  // the checkpoint a resumed run continues from
};

}  // namespace thicket
