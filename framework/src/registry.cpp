#include "thicket/framework/registry.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>


namespace thicket {

void Registry::add_scene_preset(ScenePreset preset) {
  const auto same_key = [&](const ScenePreset& known) { return known.key == preset.key; };
  if (std::any_of(scene_presets_.begin(), scene_presets_.end(), same_key)) {
    throw std::invalid_argument("Registry: scene preset '" + preset.key + "' registered twice");
  }
  scene_presets_.push_back(std::move(preset));
}

void Registry::add_scene_parameter(ParameterSpec spec) {
  const auto same_name = [&](const ParameterSpec& known) { return known.name == spec.name; };
  if (std::any_of(scene_parameters_.begin(), scene_parameters_.end(), same_name)) {
    throw std::invalid_argument("scene parameter '" + spec.name + "' registered twice");
  }
  scene_parameters_.push_back(std::move(spec));
}

void Registry::add_force_term(ComponentInfo info, std::shared_ptr<const ComponentBuilder> builder) {
  const auto same_name = [&](const ComponentInfo& known) { return known.name == info.name; };
  if (std::any_of(force_terms_.begin(), force_terms_.end(), same_name)) {
    throw std::invalid_argument("force term '" + info.name + "' registered twice");
  }
  if (!info.schema) info.schema = std::make_shared<const ParameterSchema>(info.name, info.doc);
  if (builder) force_term_builders_.emplace(info.name, std::move(builder));
  force_terms_.push_back(std::move(info));
}

void Registry::add_observer(ComponentInfo info, ObserverFactory factory) {
  if (observers_.count(info.name) != 0) {
    throw std::invalid_argument("observer '" + info.name + "' registered twice");
  }
  if (!factory) throw std::invalid_argument("observer '" + info.name + "' registered without a factory");

  // The full schema: the common trigger keys first, then what the observer declares.
  const std::shared_ptr<const ParameterSchema> common = trigger_schema();
  auto full = std::make_shared<ParameterSchema>(info.name, info.doc);
  for (const ParameterSpec& spec : common->parameters()) full->add(spec);
  for (const auto& group : common->exactly_one_groups()) full->exactly_one_of(group);
  for (const auto& group : common->at_most_one_groups()) full->at_most_one_of(group);
  if (info.schema) {
    for (const ParameterSpec& spec : info.schema->parameters()) {
      if (common->find(spec.name) != nullptr) {
        throw std::invalid_argument("observer '" + info.name + "' declares '" + spec.name +
                                    "', which is a common observer key");
      }
      full->add(spec);
    }
    for (const auto& group : info.schema->exactly_one_groups()) full->exactly_one_of(group);
    for (const auto& group : info.schema->at_most_one_groups()) full->at_most_one_of(group);
  } else {
    info.schema = std::make_shared<const ParameterSchema>(info.name, info.doc);
  }
  const std::string name = info.name;
  observers_.emplace(name, ObserverEntry{std::move(info), std::move(full), std::move(factory)});
}

const ComponentBuilder* Registry::force_term_builder(const std::string& name) const {
  const auto found = force_term_builders_.find(name);
  return found == force_term_builders_.end() ? nullptr : found->second.get();
}

void Registry::set_physics(PhysicsFactory factory) { physics_ = std::move(factory); }

void Registry::add_scene_check(SceneCheck check) { scene_checks_.push_back(std::move(check)); }

std::vector<ComponentInfo> Registry::observers() const {
  std::vector<ComponentInfo> infos;
  infos.reserve(observers_.size());
  for (const auto& [name, entry] : observers_) infos.push_back(entry.info);
  return infos;
}

bool Registry::has_observer(const std::string& type) const { return observers_.count(type) != 0; }

std::shared_ptr<const ParameterSchema> Registry::observer_schema(const std::string& type) const {
  const auto found = observers_.find(type);
  if (found == observers_.end()) throw std::invalid_argument("no observer of type '" + type + "' is registered");
  return found->second.full_schema;
}

std::unique_ptr<Observer> Registry::make_observer(const std::string& type, const Settings& params) const {
  const auto found = observers_.find(type);
  if (found == observers_.end()) throw std::invalid_argument("no observer of type '" + type + "' is registered");
  return found->second.factory(params);
}

std::unique_ptr<PhysicsModule> Registry::make_physics(const Settings& scene) const {
  if (!physics_) throw std::logic_error("no physics module is registered (call thicket::physics::register_components)");
  return physics_(scene, *this);
}

void Registry::check_scene(const Settings& scene) const {
  for (const SceneCheck& check : scene_checks_) check(scene);
  if (!scene.has("observers")) return;
  const bool has_forces = scene.has("forces");
  for (const Settings& entry : scene.sections("observers")) {
    const auto found = observers_.find(entry.text("type"));
    if (found == observers_.end()) continue;
    for (const std::string& term : found->second.info.requires_force_terms) {
      if (has_forces && scene.section("forces").has(term)) continue;
      entry.fail("type", "a scene with forces." + term + " (a " + found->first + " observer reads the " + term + " term)",
                 "no forces." + term);
    }
  }
}

std::shared_ptr<const ParameterSchema> Registry::trigger_schema() {
  auto every = std::make_shared<ParameterSchema>("every", "a periodic trigger");
  every->add(declare("strain", ParameterType::real, "observe every time the strain has grown by this much (needs flow)")
                 .greater_than(0.0));
  every->add(declare("steps", ParameterType::integer, "observe every this many time steps").at_least(1.0));
  every->exactly_one_of({"strain", "steps"});

  auto at = std::make_shared<ParameterSchema>("at", "observations at listed strains");
  at->add(declare("strains", ParameterType::real_list, "observe at the first step on or after each of these strains")
              .is_required()
              .at_least(0.0)
              .with_items(1));

  auto after = std::make_shared<ParameterSchema>("after", "the warm-up before observations start");
  after->add(declare("strain", ParameterType::real, "observations start at the first event on or after this strain")
                 .defaults_to("0")
                 .at_least(0.0));

  auto schema = std::make_shared<ParameterSchema>("observer", "the keys every observer entry accepts");
  schema->add(declare("type", ParameterType::text, "which observer this entry runs (one of the observers)").is_required());
  schema->add(declare("name", ParameterType::text,
                      "output group /observers/<name>/ and summary prefix: letters, digits, _ and -; empty = the type")
                  .defaults_to("\"\""));
  schema->add(declare("every", ParameterType::section, "observe periodically: strain | steps").of(every));
  schema->add(declare("at", ParameterType::section, "observe at listed strains").of(at));
  schema->add(declare("after", ParameterType::section, "the warm-up: events before it are skipped")
                  .of(after)
                  .defaults_to("{}"));
  schema->exactly_one_of({"every", "at"});
  return schema;
}

}  // namespace thicket
