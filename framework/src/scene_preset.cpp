#include "thicket/framework/scene_preset.hpp"

#include <algorithm>
#include <sstream>

namespace thicket {
namespace {

std::vector<std::string> split_dots(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream stream(path);
  std::string part;
  while (std::getline(stream, part, '.')) parts.push_back(part);
  return parts;
}

// The node at a dotted path of maps, or an undefined node.
YAML::Node find(const YAML::Node& root, const std::string& path) {
  YAML::Node node;
  node.reset(root);
  for (const std::string& part : split_dots(path)) {
    if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node& map = node;
    const YAML::Node child = map[part];
    if (!child.IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
    node.reset(child);
  }
  return node;
}

// Sets a dotted path unless it is written, creating maps on its way; a non-map on the way
// is left for validation to report. True when it set the value.
bool fill(YAML::Node& root, const std::string& path, const YAML::Node& value) {
  const std::vector<std::string> parts = split_dots(path);
  YAML::Node node;
  node.reset(root);
  for (std::size_t k = 0; k < parts.size(); ++k) {
    if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
    if (!node.IsMap()) return false;
    if (k + 1 == parts.size()) {
      if (node[parts[k]].IsDefined()) return false;
      node[parts[k]] = value;
      return true;
    }
    if (!node[parts[k]].IsDefined()) node[parts[k]] = YAML::Node(YAML::NodeType::Map);
    YAML::Node next = node[parts[k]];
    node.reset(next);
  }
  return false;
}

}  // namespace

std::vector<PresetFill> apply_scene_presets(YAML::Node& root, std::span<const ScenePreset> presets) {
  std::vector<PresetFill> filled;
  for (const ScenePreset& preset : presets) {
    const YAML::Node chosen = find(root, preset.key);
    if (!chosen.IsScalar()) continue;
    const auto choice = std::find_if(preset.choices.begin(), preset.choices.end(),
                                     [&](const PresetChoice& c) { return c.name == chosen.Scalar(); });
    if (choice == preset.choices.end()) continue;
    for (const PresetValue& value : choice->values) {
      if (!value.within.empty() && !find(root, value.within).IsDefined()) continue;
      if (!value.only_if.empty()) {
        const YAML::Node condition = find(root, value.only_if);
        if (!condition.IsScalar() || condition.Scalar() != value.only_if_value) continue;
      }
      if (fill(root, value.key_path, YAML::Load(value.value))) filled.push_back({value.key_path, preset.key});
    }
  }
  return filled;
}

ParameterSpec preset_parameter(const ScenePreset& preset) {
  std::vector<std::string> words;
  std::ostringstream doc;
  doc << preset.doc << ". Fills only the keys the scene leaves out:";
  for (const PresetChoice& choice : preset.choices) {
    words.push_back(choice.name);
    doc << " " << choice.name << " (" << choice.doc << ") =";
    for (std::size_t k = 0; k < choice.values.size(); ++k) {
      doc << (k ? ", " : " ") << choice.values[k].key_path << ": " << choice.values[k].value;
    }
    doc << ";";
  }
  return declare(preset.key, ParameterType::choice, doc.str()).one_of(std::move(words));
}

}  // namespace thicket
