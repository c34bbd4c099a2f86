#include "thicket/physics/components.hpp"

#include "thicket/physics/builtin_force_terms.hpp"
#include "thicket/physics/dem_scene.hpp"

namespace thicket::physics {

void register_components(thicket::Registry& registry) {
  for (ParameterSpec& spec : dem_scene_parameters()) registry.add_scene_parameter(std::move(spec));
  register_builtin_force_terms(registry);
  registry.add_scene_preset(dem_accuracy_preset());
  registry.add_scene_check(check_dem_scene);
  registry.set_physics([](const Settings& scene, const Registry& components) -> std::unique_ptr<PhysicsModule> {
    return make_dem_module(scene, components);
  });
}

}  // namespace thicket::physics
