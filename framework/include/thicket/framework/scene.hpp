#pragma once
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "thicket/framework/parameter_schema.hpp"
#include "thicket/framework/settings.hpp"

namespace thicket {

class Registry;

// A command-line override `key.path=value`; the value is parsed as YAML.
struct SceneOverride {
  std::string key_path;
  std::string value;
};

// A loaded and fully validated scene.
struct Scene {
  std::string file;          // as given on the command line
  Settings root;             // validated, defaults filled
  std::string resolved_yaml; // root.resolved() as YAML text, stored in the output file
};

// Parses SceneOverride from "key.path=value"; throws ConfigError (file "--set") if malformed.
[[nodiscard]] SceneOverride parse_override(const std::string& argument);

// Reads the YAML file, applies overrides (each must name a key the schema knows, with the same
// validation as the file), and validates the result against the registry's scene schema.
// Plugins named in the scene must already be loaded into the registry (see scene_plugin_paths).
[[nodiscard]] Scene load_scene(const std::string& file, const std::vector<SceneOverride>& overrides,
                               const Registry& registry);

// The plugin paths a scene names (validated as `plugins:` alone, relative paths resolved),
// so they can be loaded before the rest of the scene, whose observers they may define.
[[nodiscard]] std::vector<std::string> scene_plugin_paths(const std::string& file,
                                                          const std::vector<SceneOverride>& overrides);

// A plugin the scene names, with where it is named (for an error if it cannot be loaded).
struct ScenePlugin {
  std::string path;      // resolved against the scene's folder
  SourceLocation where;
  std::string key_path;  // plugins[k]
};
[[nodiscard]] std::vector<ScenePlugin> scene_plugins(const std::string& file,
                                                     const std::vector<SceneOverride>& overrides);

// The top-level scene schema: framework keys plus what the registry's components declare.
[[nodiscard]] ParameterSchema scene_schema(const Registry& registry);

}  // namespace thicket
