#pragma once
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "thicket/framework/parameter_binding.hpp"
#include "thicket/framework/parameter_schema.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/framework/settings.hpp"
#include "thicket/physics/dem_module.hpp"
#include "thicket/physics/integrator_parameters.hpp"

namespace thicket::physics {

// The top-level scene keys the DEM declares, each with its schema (the single source for
// validation, `thicket list` and docs/config-reference.md).
[[nodiscard]] std::vector<ParameterSpec> dem_scene_parameters();
// `accuracy: fast | balanced | accurate`: the time-step safety, the contact stiffness and the
// lubrication range and model, at values the speed-accuracy study measured
// (docs/speed-accuracy.md, bench/accuracy/speed_accuracy_study.py).
[[nodiscard]] ScenePreset dem_accuracy_preset();
// The `integrator` section, bound to its struct (whose initialisers are the defaults).
[[nodiscard]] ParameterBinding<IntegratorParameters> integrator_binding();

// Combinations the schema cannot see alone (particles.count without volume_fraction, density
// and stokes_number both given, explicit particles without a box or outside it, run.strain or
// a strain trigger without flow, ...). Throws ConfigError through Settings::fail, pointing at
// the key.
void check_dem_scene(const Settings& scene);

// The most spheres a scene may have: particle indices are 32-bit in the contact and neighbour lists.
inline constexpr double max_particle_count = static_cast<double>(std::numeric_limits<std::uint32_t>::max());

// The smallest warm-up (`after.strain`, 0 without one) of the scene's observers; nullopt
// without observers.
[[nodiscard]] std::optional<double> earliest_observer_warm_up(const Settings& scene);
// A ConfigError at the first observer that starts before `strain` (its after.strain, or its
// type without one), saying `why` the model still changes until then.
void check_observers_start_after(const Settings& scene, double strain, const std::string& why);
// The strain until which `stiffness: auto` adapts: auto_stiffness.until, or the earliest
// warm-up of the observers (a ConfigError when there is none).
[[nodiscard]] double stiffness_settle_strain(const Settings& scene);

// Builds the module from a validated, checked scene: the particles (packing, explicit list or
// a previous run's /final/), the force terms it names (built through `registry`, which holds
// the built-in terms and the plugins'), the time step. What can only be known now (an
// unreadable restart file, a fixed time step above the stability limit, a packing the
// generator cannot make) is a ConfigError at the key responsible.
[[nodiscard]] std::unique_ptr<DemModule> make_dem_module(const Settings& scene, const Registry& registry);
// The same with the built-in force terms only.
[[nodiscard]] std::unique_ptr<DemModule> make_dem_module(const Settings& scene);

}  // namespace thicket::physics
