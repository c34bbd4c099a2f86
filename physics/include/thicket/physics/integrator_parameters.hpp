#pragma once
#include <cstdint>

namespace thicket::physics {

// The scene's `integrator` section; the member initialisers are its defaults
// (dem_scene_parameters.cpp binds them to the keys).
struct IntegratorParameters {
  double timestep = 0.0;
  bool timestep_is_auto = true;  // timestep: auto
  double safety = 1.0;
  bool adapt = true;
  bool allow_unstable = false;
  std::int64_t threads = 1;
  // Verlet-list skin in units of the smallest diameter. 0.15 d_s: with the flow-relative
  // rebuild rule a rebuild still comes only every few thousand steps in the reference scene,
  // and the list is ~25% shorter than at 0.3 (docs/benchmarks.md).
  double neighbour_skin = 0.15;
};

}  // namespace thicket::physics
