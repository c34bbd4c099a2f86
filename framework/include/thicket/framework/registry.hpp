#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "thicket/framework/observer.hpp"
#include "thicket/framework/parameter_schema.hpp"
#include "thicket/framework/physics_module.hpp"
#include "thicket/framework/scene_preset.hpp"
#include "thicket/framework/settings.hpp"

namespace thicket {

// A named, documented component with its declared parameters.
struct ComponentInfo {
  std::string name;
  std::string doc;
  std::shared_ptr<const ParameterSchema> schema;
  // An observer that reads what a force term makes (e.g. mobilization: the contact term's
  // friction law) names the term here; a scene without it is refused at the observer's `type`.
  std::vector<std::string> requires_force_terms = {};
};

using ObserverFactory = std::function<std::unique_ptr<Observer>(const Settings& params)>;

class Registry;
// Builds the physics module from the whole validated scene (and its seed), with the registry
// that holds the components it builds from (its force terms).
using PhysicsFactory = std::function<std::unique_ptr<PhysicsModule>(const Settings& scene, const Registry& registry)>;

// What builds a component of a kind the framework does not know (a force term: its interface
// belongs to the physics library, thicket/physics/force_term_registry.hpp). The physics
// derives its builder from this and gets it back with dynamic_cast; the framework only keeps
// it with the component's name, doc and schema.
class ComponentBuilder {
 public:
  virtual ~ComponentBuilder() = default;
  ComponentBuilder() = default;
  ComponentBuilder(const ComponentBuilder&) = delete;
  ComponentBuilder& operator=(const ComponentBuilder&) = delete;
};
// Checks a validated scene for combinations its keys cannot see alone (a strain trigger
// without flow, a packing denser than the generator can make); throws ConfigError.
using SceneCheck = std::function<void(const Settings& scene)>;

// What this run can build, owned by the run (no global self-registration). Built-ins are
// added by explicit calls (thicket::physics::register_components, ...), plugins by their entry.
class Registry {
 public:
  // Top-level scene keys declared by the physics module (particles, box, volume_fraction, ...).
  void add_scene_parameter(ParameterSpec spec);
  // A force term: its parameters (under forces.<name>) and what builds it (null: declared
  // only, e.g. in a test of validation; a physics module then refuses to build a scene naming it).
  void add_force_term(ComponentInfo info, std::shared_ptr<const ComponentBuilder> builder = nullptr);
  void add_observer(ComponentInfo info, ObserverFactory factory);
  void set_physics(PhysicsFactory factory);
  void add_scene_check(SceneCheck check);
  // A scene key whose choices fill other keys (scene_preset.hpp), applied before validation.
  void add_scene_preset(ScenePreset preset);

  [[nodiscard]] const std::vector<ParameterSpec>& scene_parameters() const { return scene_parameters_; }
  // In registration order: built-ins first, then each plugin's, in the order of `plugins:`.
  [[nodiscard]] const std::vector<ComponentInfo>& force_terms() const { return force_terms_; }
  // The builder registered with the force term `name` (null if none, or no such term).
  [[nodiscard]] const ComponentBuilder* force_term_builder(const std::string& name) const;
  [[nodiscard]] const std::vector<ScenePreset>& scene_presets() const { return scene_presets_; }
  [[nodiscard]] std::vector<ComponentInfo> observers() const;
  [[nodiscard]] bool has_observer(const std::string& type) const;
  // The observer's schema including the common keys (type, name, every, at, after).
  [[nodiscard]] std::shared_ptr<const ParameterSchema> observer_schema(const std::string& type) const;
  [[nodiscard]] std::unique_ptr<Observer> make_observer(const std::string& type, const Settings& params) const;
  [[nodiscard]] std::unique_ptr<PhysicsModule> make_physics(const Settings& scene) const;
  // The scene checks, then the force terms each observer of the scene requires.
  void check_scene(const Settings& scene) const;

  // The keys every observer entry accepts, declared once.
  [[nodiscard]] static std::shared_ptr<const ParameterSchema> trigger_schema();

 private:
  struct ObserverEntry {
    ComponentInfo info;
    std::shared_ptr<const ParameterSchema> full_schema;
    ObserverFactory factory;
  };
  std::vector<ParameterSpec> scene_parameters_;
  std::vector<ComponentInfo> force_terms_;
  std::map<std::string, std::shared_ptr<const ComponentBuilder>> force_term_builders_;
  std::map<std::string, ObserverEntry> observers_;
  PhysicsFactory physics_;
  std::vector<SceneCheck> scene_checks_;
  std::vector<ScenePreset> scene_presets_;
};

}  // namespace thicket
