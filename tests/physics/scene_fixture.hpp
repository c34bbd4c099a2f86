#pragma once
// A test fixture for scenes given as YAML text: validated and checked as load_scene does it,
// against a registry holding the physics components.
#include <gtest/gtest.h>

#include <string>

#include <yaml-cpp/yaml.h>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/framework/settings.hpp"
#include "thicket/physics/components.hpp"

namespace thicket::physics {

class SceneFixture : public ::testing::Test {
 protected:
  SceneFixture() { register_components(registry_); }

  Settings scene(const std::string& yaml) {
    const SettingsBuilder builder("scene.yaml", ::testing::TempDir());
    Settings settings = builder.build(YAML::Load(yaml), scene_schema(registry_));
    registry_.check_scene(settings);
    return settings;
  }

  // The key path of the ConfigError the scene raises (checks or factory); "" if none. The
  // message is kept in last_message_.
  std::string error_key(const std::string& yaml) {
    try {
      const Settings settings = scene(yaml);
      (void)registry_.make_physics(settings);
    } catch (const ConfigError& error) {
      last_message_ = error.what();
      return error.key_path();
    }
    return "";
  }

  Registry registry_;
  std::string last_message_;
};

}  // namespace thicket::physics
