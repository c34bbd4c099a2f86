#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/linear_algebra.hpp"
#include "thicket/framework/parameter_schema.hpp"

namespace thicket {

// A validated section of the scene: every key is known, typed, in bounds, with defaults filled.
// Components read their parameters from here and report their own semantic errors (a value
// valid alone but not with another) through fail(), which points at the key in the file.
class Settings {
 public:
  Settings() = default;

  [[nodiscard]] bool has(std::string_view key) const;  // given, or filled from a default
  [[nodiscard]] bool given(std::string_view key) const; // written in the scene or by --set
  [[nodiscard]] double real(std::string_view key) const;
  [[nodiscard]] std::int64_t integer(std::string_view key) const;
  [[nodiscard]] bool boolean(std::string_view key) const;
  [[nodiscard]] std::string text(std::string_view key) const;  // text, choice, path (resolved)
  [[nodiscard]] Vec3 vector3(std::string_view key) const;
  [[nodiscard]] std::vector<double> reals(std::string_view key) const;
  [[nodiscard]] bool is_auto(std::string_view key) const;       // a real_or_auto set to `auto`
  [[nodiscard]] const Settings& section(std::string_view key) const;
  [[nodiscard]] const std::vector<Settings>& sections(std::string_view key) const;
  // The keys present in this section, in schema order.
  [[nodiscard]] std::vector<std::string> keys() const;

  // Where a key's value is (or, for an absent key, where this section is). An item of a
  // path list is addressed as "key[k]".
  [[nodiscard]] SourceLocation location(std::string_view key) const;
  [[nodiscard]] SourceLocation location() const { return location_; }
  // Dotted path of a key from the scene root, e.g. "forces.contact.stiffness".
  [[nodiscard]] std::string key_path(std::string_view key) const;
  [[nodiscard]] const std::string& key_path() const { return path_; }
  [[noreturn]] void fail(std::string_view key, std::string expected, std::string got) const;

  // The resolved values (defaults filled) as YAML, e.g. to store in the output file.
  [[nodiscard]] const YAML::Node& resolved() const { return resolved_; }

 private:
  friend class SettingsBuilder;
  [[nodiscard]] const YAML::Node value(std::string_view key) const;

  YAML::Node resolved_ = YAML::Node(YAML::NodeType::Map);
  std::string path_;
  SourceLocation location_;
  std::map<std::string, SourceLocation, std::less<>> locations_;
  std::map<std::string, bool, std::less<>> given_;
  std::map<std::string, Settings, std::less<>> sections_;
  std::map<std::string, std::vector<Settings>, std::less<>> lists_;
};

// A part of the tree that came from a `--set key.path=value` argument, not from the file:
// values at or under `key_path` are reported in file "--set", line 1, counting columns from
// `value_column` (where the value starts in the argument); the key itself at column 1.
// Relative paths there are relative to the current directory, as typed.
// A key a scene preset filled (scene_preset.hpp) is reported at `filled_by`, where the
// preset's own key is written.
struct OverrideOrigin {
  std::string key_path;
  int value_column = 1;
  std::optional<SourceLocation> filled_by;
};

// Validates a YAML node against a schema and builds Settings. Throws ConfigError on the
// first mistake found, in document order.
class SettingsBuilder {
 public:
  // `file` names the source in messages; `base_dir` resolves relative `path` values.
  SettingsBuilder(std::string file, std::string base_dir, std::vector<OverrideOrigin> overrides = {});
  [[nodiscard]] Settings build(const YAML::Node& node, const ParameterSchema& schema,
                               const std::string& key_path = "") const;

 private:
  class Validator;  // the recursive walk, in settings.cpp
  std::string file_;
  std::string base_dir_;
  std::vector<OverrideOrigin> overrides_;
};

}  // namespace thicket
