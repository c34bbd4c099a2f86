#include "thicket/app/scene_setup.hpp"

#include "thicket/framework/config_error.hpp"
#include "thicket/observers/builtin_observers.hpp"
#include "thicket/physics/components.hpp"

namespace thicket::app {

void register_builtins(Registry& registry) {
  physics::register_components(registry);
  observers::register_builtin_observers(registry);
}

std::vector<SceneOverride> parse_overrides(const std::vector<std::string>& arguments) {
  std::vector<SceneOverride> overrides;
  overrides.reserve(arguments.size());
  for (const std::string& argument : arguments) overrides.push_back(parse_override(argument));
  return overrides;
}

void load_plugins(const std::string& scene_file, const std::vector<SceneOverride>& overrides,
                  PluginLibraries& plugins, Registry& registry) {
  for (const ScenePlugin& plugin : scene_plugins(scene_file, overrides)) {
    try {
      plugins.load(plugin.path, registry);
    } catch (const std::exception& error) {
      throw ConfigError(plugin.where, plugin.key_path, "a loadable thicket plugin", error.what());
    }
  }
}

}  // namespace thicket::app
