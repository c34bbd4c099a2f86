#pragma once
#include <string>
#include <vector>

#include "thicket/framework/plugin_loader.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/framework/scene.hpp"

namespace thicket::app {

// The built-ins, added by explicit calls: no static self-registration.
void register_builtins(Registry& registry);

// `--set key.path=value` arguments, parsed (ConfigError on a malformed one).
[[nodiscard]] std::vector<SceneOverride> parse_overrides(const std::vector<std::string>& arguments);

// Loads the plugins a scene names into the registry; a failure points at the plugins entry.
void load_plugins(const std::string& scene_file, const std::vector<SceneOverride>& overrides,
                  PluginLibraries& plugins, Registry& registry);

}  // namespace thicket::app
