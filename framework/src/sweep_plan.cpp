#include "thicket/framework/sweep_plan.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace thicket {
namespace {

SourceLocation at(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

std::string describe(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a list";
  if (node.IsNull()) return "nothing";
  return "'" + node.Scalar() + "'";
}

// The value as YAML text for an override (flow style, so `[1, 2]` stays one argument).
std::string as_text(const YAML::Node& value) {
  YAML::Emitter emitter;
  emitter << YAML::Flow << value;
  return emitter.c_str();
}

std::string point_name(std::size_t index) {
  std::ostringstream name;
  name << "point-" << std::setw(4) << std::setfill('0') << index;
  return name.str();
}

// Appends the Cartesian product of one grid block (a map of key: [values]), the last key fastest
// (as nested loops in file order), numbering the points after those already in the plan.
void add_block(SweepPlan& plan, const std::string& file, const YAML::Node& block, const std::string& path,
               const std::vector<SceneOverride>& common) {
  std::vector<std::string> keys;
  std::vector<std::vector<YAML::Node>> values;
  std::vector<std::vector<SourceLocation>> places;
  for (const auto& entry : block) {
    const std::string key = entry.first.as<std::string>();
    if (!entry.second.IsSequence() || entry.second.size() == 0) {
      throw ConfigError(at(file, entry.second), path + "." + key, "a non-empty list of values", describe(entry.second));
    }
    keys.push_back(key);
    if (std::find(plan.keys.begin(), plan.keys.end(), key) == plan.keys.end()) plan.keys.push_back(key);
    values.emplace_back();
    places.emplace_back();
    for (const auto& value : entry.second) {
      values.back().push_back(value);
      places.back().push_back(at(file, value));
    }
  }
  std::size_t count = 1;
  for (const auto& list : values) count *= list.size();
  for (std::size_t index = 0; index < count; ++index) {
    SweepPoint point;
    point.name = point_name(plan.points.size());
    point.overrides = common;
    std::size_t rest = index;
    std::vector<std::size_t> digits(values.size());
    for (std::size_t k = values.size(); k-- > 0;) {
      digits[k] = rest % values[k].size();
      rest /= values[k].size();
    }
    for (std::size_t k = 0; k < values.size(); ++k) {
      point.overrides.push_back({keys[k], as_text(values[k][digits[k]])});
      point.grid_keys.push_back(keys[k]);
      point.where.push_back(places[k][digits[k]]);
    }
    plan.points.push_back(std::move(point));
  }
}

}  // namespace

SweepPlan read_sweep_plan(const std::string& file) {
  const SourceLocation whole{file, 0, 0};
  std::error_code status;
  if (!std::filesystem::is_regular_file(file, status)) throw ConfigError(whole, "", "a sweep file", "no such file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& error) {
    throw ConfigError({file, error.mark.line + 1, error.mark.column + 1}, "", "valid YAML", error.msg);
  }
  if (!root.IsMap()) throw ConfigError({file, 1, 1}, "", "a map with base, grid (and output, set)", describe(root));
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    if (key != "base" && key != "output" && key != "grid" && key != "set") {
      throw ConfigError(at(file, entry.first), key, "one of the keys base, output, grid, set", "unknown key '" + key + "'");
    }
  }

  SweepPlan plan;
  plan.file = file;
  const YAML::Node base = root["base"];
  if (!base || !base.IsScalar()) {
    throw ConfigError(base ? at(file, base) : SourceLocation{file, 1, 1}, "base", "the path of the base scene",
                      base ? describe(base) : "no base");
  }
  plan.base_scene = (folder / base.Scalar()).lexically_normal().string();
  if (!std::filesystem::is_regular_file(plan.base_scene, status)) {
    throw ConfigError(at(file, base), "base", "an existing scene file", "'" + plan.base_scene + "' does not exist");
  }
  const YAML::Node output = root["output"];
  if (output && !output.IsScalar()) throw ConfigError(at(file, output), "output", "a folder path", describe(output));
  plan.output_dir =
      (folder / (output ? output.Scalar() : std::filesystem::path(file).stem().string())).lexically_normal().string();

  std::vector<SceneOverride> common;
  const YAML::Node set = root["set"];
  if (set) {
    if (!set.IsMap()) throw ConfigError(at(file, set), "set", "a map of key.path: value", describe(set));
    for (const auto& entry : set) common.push_back({entry.first.as<std::string>(), as_text(entry.second)});
  }

  const YAML::Node grid = root["grid"];
  const std::string grid_shape = "a map of key.path: [values] (at least one key), or a list of such maps";
  if (!grid || !(grid.IsMap() || grid.IsSequence()) || grid.size() == 0) {
    throw ConfigError(grid ? at(file, grid) : SourceLocation{file, 1, 1}, "grid", grid_shape,
                      grid ? describe(grid) : "no grid");
  }
  if (grid.IsMap()) {
    add_block(plan, file, grid, "grid", common);
  } else {
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const std::string path = "grid[" + std::to_string(k) + "]";
      if (!grid[k].IsMap() || grid[k].size() == 0) {
        throw ConfigError(at(file, grid[k]), path, "a map of key.path: [values] (at least one key)", describe(grid[k]));
      }
      add_block(plan, file, grid[k], path, common);
    }
  }
  return plan;
}

}  // namespace thicket
