#pragma once
#include <string>
#include <vector>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/scene.hpp"

namespace thicket {

// One point of a sweep: the base scene with these overrides (the sweep's `set`, then the grid
// values), run into `<output>/<name>.h5`.
struct SweepPoint {
  std::string name;                     // point-0000, point-0001, ... in grid order
  std::vector<SceneOverride> overrides;
  std::vector<std::string> grid_keys;   // the keys the grid sets at this point (its block's)
  std::vector<SourceLocation> where;    // for each of them, where the sweep file writes its value
};

// A sweep file (docs/sweeps.md):
//   base: scene.yaml                 # the scene every point starts from (relative to this file)
//   output: sweeps/mu-phi            # folder of the points' files and index.yaml (default: the file's stem)
//   grid:                            # the Cartesian product, the last key varying fastest
//     forces.contact.friction: [1.0e-4, 0.1, 1]
//     volume_fraction: [0.50, 0.55]
//   set: {run.strain: 12}            # optional: the same overrides for every point
// `grid` may also be a list of such maps: the union of their products, in list order (e.g. a
// different range of volume_fraction for each friction coefficient).
struct SweepPlan {
  std::string file;         // the sweep file, as given
  std::string base_scene;   // resolved against the sweep file's folder
  std::string output_dir;   // resolved against the sweep file's folder
  std::vector<std::string> keys;  // the grid's key paths, in order of first appearance
  std::vector<SweepPoint> points;
};

// Reads and checks the sweep file; a mistake is a ConfigError naming the file, line, column and
// key. The points' scenes are not loaded here (load_scene with each point's overrides does that).
[[nodiscard]] SweepPlan read_sweep_plan(const std::string& file);

}  // namespace thicket
