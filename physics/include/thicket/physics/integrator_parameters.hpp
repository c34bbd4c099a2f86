#pragma once
#include <cstdint>
#include <optional>
#include <string>

namespace thicket::physics {

// integrator.multiple_timestep: r-RESPA (Tuckerman, Berne & Martyna, J. Chem. Phys. 97, 1990
// (1992)): the `inner` term on substeps of the step, every other term once per step.
enum class TouchingPairsStep { inner, outer };

struct MultipleTimestepParameters {
  std::string inner = "contact";
  // Where the touching pairs of a term that can evaluate them apart (the lubrication acting in
  // overlap, the contacts' dashpot) act: on the substeps with the contacts, or once per step.
  TouchingPairsStep touching_pairs = TouchingPairsStep::inner;
  // The largest substep; auto = safety x the inner term's own auto step (t_c/50 for contact).
  double inner_timestep = 0.0;
  bool inner_timestep_is_auto = true;
};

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
  // Absent: one step for every term (velocity Verlet).
  std::optional<MultipleTimestepParameters> multiple_timestep;
};

}  // namespace thicket::physics
