#include "thicket/framework/settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <utility>

#include "nearest_name.hpp"
#include "schema_text.hpp"

namespace thicket {

// ---------------------------------------------------------------------------------------------
// Settings: read access to a validated section. Asking for a key the schema did not fill, or as
// the wrong type, is a mistake in the component's code, not in the scene: std::logic_error.

namespace {

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

std::string item_path(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

template <typename T>
T convert(const YAML::Node& node, const std::string& path, const char* type) {
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw std::logic_error("scene key '" + path + "' is not " + type);
  }
}

}  // namespace

const YAML::Node Settings::value(std::string_view key) const {
  if (!has(key)) throw std::logic_error("scene key '" + key_path(key) + "' is not set");
  const YAML::Node& map = resolved_;
  return map[std::string(key)];
}

bool Settings::has(std::string_view key) const { return given_.find(key) != given_.end(); }

bool Settings::given(std::string_view key) const {
  const auto found = given_.find(key);
  return found != given_.end() && found->second;
}

double Settings::real(std::string_view key) const { return convert<double>(value(key), key_path(key), "a real"); }

std::int64_t Settings::integer(std::string_view key) const {
  return convert<std::int64_t>(value(key), key_path(key), "an integer");
}

bool Settings::boolean(std::string_view key) const { return convert<bool>(value(key), key_path(key), "a boolean"); }

std::string Settings::text(std::string_view key) const {
  const YAML::Node node = value(key);
  if (!node.IsScalar()) throw std::logic_error("scene key '" + key_path(key) + "' is not a text");
  return node.Scalar();
}

Vec3 Settings::vector3(std::string_view key) const {
  const std::vector<double> values = reals(key);
  if (values.size() != 3) throw std::logic_error("scene key '" + key_path(key) + "' is not a vector3");
  return {values[0], values[1], values[2]};
}

std::vector<double> Settings::reals(std::string_view key) const {
  return convert<std::vector<double>>(value(key), key_path(key), "a list of reals");
}

bool Settings::is_auto(std::string_view key) const {
  const YAML::Node node = value(key);
  return node.IsScalar() && node.Scalar() == "auto";
}

const Settings& Settings::section(std::string_view key) const {
  const auto found = sections_.find(key);
  if (found == sections_.end()) throw std::logic_error("scene section '" + key_path(key) + "' is not set");
  return found->second;
}

const std::vector<Settings>& Settings::sections(std::string_view key) const {
  const auto found = lists_.find(key);
  if (found == lists_.end()) throw std::logic_error("scene list '" + key_path(key) + "' is not set");
  return found->second;
}

std::vector<std::string> Settings::keys() const {
  // The resolved map is filled in schema order and yaml-cpp keeps insertion order.
  std::vector<std::string> names;
  for (auto entry = resolved_.begin(); entry != resolved_.end(); ++entry) names.push_back(entry->first.Scalar());
  return names;
}

SourceLocation Settings::location(std::string_view key) const {
  const auto found = locations_.find(key);
  return found == locations_.end() ? location_ : found->second;
}

std::string Settings::key_path(std::string_view key) const { return child_path(path_, key); }

void Settings::fail(std::string_view key, std::string expected, std::string got) const {
  throw ConfigError(location(key), key_path(key), std::move(expected), std::move(got));
}

// ---------------------------------------------------------------------------------------------
// SettingsBuilder: the schema walk.

namespace {

std::string with_bounds(std::string noun, const Bounds& bounds) {
  const std::string limits = describe_bounds(bounds);
  return limits.empty() ? noun : noun + " " + limits;
}

std::string describe_count(const ParameterSpec& spec) {
  if (spec.max_items && *spec.max_items == spec.min_items) return "exactly " + std::to_string(spec.min_items);
  if (spec.max_items && spec.min_items > 0) {
    return std::to_string(spec.min_items) + " to " + std::to_string(*spec.max_items);
  }
  if (spec.max_items) return "at most " + std::to_string(*spec.max_items);
  if (spec.min_items > 0) return "at least " + std::to_string(spec.min_items);
  return "";
}

// The phrase after "expected" for one value of this parameter.
std::string describe_expected(const ParameterSpec& spec) {
  const std::string count = describe_count(spec);
  const std::string items = count.empty() ? "" : " (" + count + ")";
  switch (spec.type) {
    case ParameterType::real: return with_bounds("a real", spec.bounds);
    case ParameterType::integer: return with_bounds("a whole number", spec.bounds);
    case ParameterType::boolean: return "true or false";
    case ParameterType::text: return "a text";
    case ParameterType::choice: return "one of " + quoted_list(spec.choices);
    case ParameterType::path: return "a file path";
    case ParameterType::path_list: return "a list of file paths" + items;
    case ParameterType::vector3: return "a list of 3 reals [x, y, z]";
    case ParameterType::real_list: return "a list of " + with_bounds("reals", spec.bounds) + items;
    case ParameterType::real_or_auto: return with_bounds("a real", spec.bounds) + " or 'auto'";
    case ParameterType::section:
      return spec.section && !spec.section->name().empty() ? "a map of " + spec.section->name() + " keys" : "a map";
    case ParameterType::section_list: return "a list of maps" + items;
  }
  return "a value";
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::optional<std::string> nearest = nearest_name(word, candidates);
  return nearest ? " (did you mean '" + *nearest + "'?)" : "";
}

std::vector<std::string> parameter_names(const ParameterSchema& schema) {
  std::vector<std::string> names;
  for (const ParameterSpec& spec : schema.parameters()) names.push_back(spec.name);
  return names;
}

bool starts_below(const std::string& path, const std::string& prefix) {
  if (prefix.empty()) return !path.empty();
  return path.size() > prefix.size() && path.compare(0, prefix.size(), prefix) == 0 &&
         (path[prefix.size()] == '.' || path[prefix.size()] == '[');
}

YAML::Node flow_sequence() {
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  return list;
}

// Where a node is: its dotted path, where messages about it point, and whether its text is a
// schema default (then every message points at the enclosing section in the scene) or comes
// from a `--set` argument.
struct Place {
  std::string path;
  SourceLocation where;
  bool from_default = false;
  bool from_override = false;
};

}  // namespace

class SettingsBuilder::Validator {
 public:
  explicit Validator(const SettingsBuilder& builder) : builder_(builder) {}

  Settings section(const YAML::Node& node, const ParameterSchema& schema, const Place& place) const;

 private:
  // One validated value, before it is put into its section in schema order.
  struct Filled {
    YAML::Node resolved;
    SourceLocation where;
    std::optional<Settings> section;
    std::optional<std::vector<Settings>> items;
    std::vector<SourceLocation> item_locations;  // of each item of a path_list
  };

  Filled fill(const ParameterSpec& spec, const YAML::Node& node, const Place& place) const;
  Filled fill_default(const ParameterSpec& spec, const Place& section_place) const;
  double real(const YAML::Node& node, const Bounds& bounds, const Place& place, const std::string& expected) const;
  std::int64_t integer(const YAML::Node& node, const Bounds& bounds, const Place& place) const;
  std::string path(const YAML::Node& node, const Place& place) const;
  std::vector<Settings> section_list(const ParameterSpec& spec, const YAML::Node& node, const Place& place,
                                     YAML::Node& resolved) const;
  void check_count(const ParameterSpec& spec, const YAML::Node& node, const Place& place) const;
  void check_groups(const ParameterSchema& schema,
                    const std::vector<std::pair<std::string, SourceLocation>>& given_keys, const Place& place) const;

  [[nodiscard]] Place value_place(const YAML::Node& value, std::string path, const Place& parent,
                                  const SourceLocation& key_where) const;
  [[nodiscard]] SourceLocation key_location(const YAML::Node& key, const std::string& path, const Place& parent) const;
  [[nodiscard]] SourceLocation file_location(const YAML::Mark& mark) const;
  [[nodiscard]] const OverrideOrigin* covering_override(const std::string& path) const;
  [[nodiscard]] const OverrideOrigin* override_below(const std::string& path) const;
  [[nodiscard]] static SourceLocation override_location(const OverrideOrigin& origin);
  [[noreturn]] static void fail(const Place& place, std::string expected, std::string got) {
    throw ConfigError(place.where, place.path, std::move(expected), std::move(got));
  }

  const SettingsBuilder& builder_;
};

SourceLocation SettingsBuilder::Validator::file_location(const YAML::Mark& mark) const {
  return {builder_.file_, mark.line + 1, mark.column + 1};
}

// The most specific override at or above `path`: a later `--set` of a sub-key replaced that
// part of an earlier one, and scene.cpp drops origins that a later `--set` replaced entirely.
const OverrideOrigin* SettingsBuilder::Validator::covering_override(const std::string& path) const {
  const OverrideOrigin* best = nullptr;
  for (const OverrideOrigin& origin : builder_.overrides_) {
    if (origin.key_path == path || starts_below(path, origin.key_path)) {
      if (best == nullptr || origin.key_path.size() >= best->key_path.size()) best = &origin;
    }
  }
  return best;
}

const OverrideOrigin* SettingsBuilder::Validator::override_below(const std::string& path) const {
  for (const OverrideOrigin& origin : builder_.overrides_) {
    if (starts_below(origin.key_path, path)) return &origin;
  }
  return nullptr;
}

SourceLocation SettingsBuilder::Validator::override_location(const OverrideOrigin& origin) {
  return origin.filled_by ? *origin.filled_by : SourceLocation{"--set", 1, 1};
}

SourceLocation SettingsBuilder::Validator::key_location(const YAML::Node& key, const std::string& path,
                                                        const Place& parent) const {
  if (parent.from_default) return parent.where;
  if (const OverrideOrigin* origin = covering_override(path)) {
    const YAML::Mark mark = key.Mark();
    if (origin->filled_by || origin->key_path == path || mark.is_null()) return override_location(*origin);
    // A key inside the override's value, e.g. `--set forces={contact: {stifness: 1}}`.
    return {"--set", mark.line + 1, mark.line == 0 ? origin->value_column + mark.column : mark.column + 1};
  }
  if (key.Mark().is_null()) {
    const OverrideOrigin* below = override_below(path);
    return below ? override_location(*below) : parent.where;
  }
  return file_location(key.Mark());
}

Place SettingsBuilder::Validator::value_place(const YAML::Node& value, std::string path, const Place& parent,
                                              const SourceLocation& key_where) const {
  Place place{std::move(path), key_where, parent.from_default, false};
  if (parent.from_default) return place;
  const YAML::Mark mark = value.Mark();
  if (const OverrideOrigin* origin = covering_override(place.path)) {
    if (origin->filled_by) {
      place.where = *origin->filled_by;
      return place;
    }
    place.from_override = true;
    if (mark.is_null()) {
      place.where = {"--set", 1, origin->value_column};
    } else {
      place.where = {"--set", mark.line + 1, mark.line == 0 ? origin->value_column + mark.column : mark.column + 1};
    }
    return place;
  }
  if (mark.is_null()) {
    // A map an override or a preset created.
    if (const OverrideOrigin* below = override_below(place.path)) place.where = override_location(*below);
    return place;
  }
  // yaml-cpp marks an empty value (`key:` and nothing) where the next token starts; the key is
  // where the reader looks.
  if (!value.IsNull()) place.where = file_location(mark);
  return place;
}

Settings SettingsBuilder::Validator::section(const YAML::Node& node, const ParameterSchema& schema,
                                             const Place& place) const {
  if (node.IsDefined() && !node.IsNull() && !node.IsMap()) {
    fail(place, schema.name().empty() ? "a map" : "a map of " + schema.name() + " keys", describe_found(node));
  }
  Settings settings;
  settings.path_ = place.path;
  settings.location_ = place.where;

  // Pass 1, in document order: every written key is known, written once, and valid.
  std::map<std::string, Filled> written;
  std::vector<std::pair<std::string, SourceLocation>> given_keys;  // in document order
  if (node.IsMap()) {
    for (auto entry = node.begin(); entry != node.end(); ++entry) {
      const YAML::Node key = entry->first;
      const YAML::Node value = entry->second;
      const std::string name = key.IsScalar() ? key.Scalar() : std::string();
      const std::string path = child_path(place.path, name);
      const SourceLocation key_where = key_location(key, path, place);
      if (!key.IsScalar()) {
        fail({place.path, key_where}, "a key name", describe_found(key));
      }
      const ParameterSpec* spec = schema.find(name);
      if (spec == nullptr) {
        const std::vector<std::string> names = parameter_names(schema);
        const std::string expected = names.empty() ? "no keys here" : "one of the keys " + quoted_list(names);
        fail({path, key_where}, expected, "'" + name + "'" + did_you_mean(name, names));
      }
      if (written.count(name) != 0) fail({path, key_where}, "each key once", "'" + name + "' a second time");
      given_keys.emplace_back(name, key_where);
      written.emplace(name, fill(*spec, value, value_place(value, path, place, key_where)));
    }
  }

  // Pass 2: what is missing. Required keys first, then the groups.
  for (const ParameterSpec& spec : schema.parameters()) {
    if (spec.required && written.count(spec.name) == 0) {
      fail({child_path(place.path, spec.name), place.where}, "key '" + spec.name + "' (" + describe_expected(spec) + ")",
           "nothing");
    }
  }
  check_groups(schema, given_keys, place);

  // Pass 3, in schema order: written values, then defaults. A default of a key in a group is
  // not filled when another key of that group is written (it would make two of them present).
  const auto group_taken = [&](const std::string& name) {
    const auto taken_in = [&](const std::vector<std::vector<std::string>>& groups) {
      for (const std::vector<std::string>& group : groups) {
        bool member = false;
        bool other_written = false;
        for (const std::string& key : group) {
          if (key == name) member = true;
          else if (written.count(key) != 0) other_written = true;
        }
        if (member && other_written) return true;
      }
      return false;
    };
    return taken_in(schema.exactly_one_groups()) || taken_in(schema.at_most_one_groups());
  };
  for (const ParameterSpec& spec : schema.parameters()) {
    std::optional<Filled> filled;
    const bool is_given = written.count(spec.name) != 0;
    if (is_given) {
      filled = std::move(written.at(spec.name));
    } else if (!spec.default_value.empty() && !group_taken(spec.name)) {
      filled = fill_default(spec, place);
    }
    if (!filled) continue;
    settings.resolved_[spec.name] = filled->resolved;
    settings.locations_[spec.name] = filled->where;
    for (std::size_t k = 0; k < filled->item_locations.size(); ++k) {
      settings.locations_[spec.name + "[" + std::to_string(k) + "]"] = filled->item_locations[k];
    }
    settings.given_[spec.name] = is_given;
    if (filled->section) settings.sections_.emplace(spec.name, std::move(*filled->section));
    if (filled->items) settings.lists_.emplace(spec.name, std::move(*filled->items));
  }
  return settings;
}

void SettingsBuilder::Validator::check_groups(const ParameterSchema& schema,
                                              const std::vector<std::pair<std::string, SourceLocation>>& given_keys,
                                              const Place& place) const {
  const auto check = [&](const std::vector<std::string>& group, bool at_least_one) {
    // The group's written keys in document order, so the one reported is the later one.
    std::vector<std::pair<std::string, SourceLocation>> present;
    for (const auto& given : given_keys) {
      if (std::find(group.begin(), group.end(), given.first) != group.end()) present.push_back(given);
    }
    const bool has_default = std::any_of(group.begin(), group.end(), [&](const std::string& key) {
      const ParameterSpec* spec = schema.find(key);
      return spec != nullptr && !spec->default_value.empty();
    });
    const std::string expected = (at_least_one ? "exactly one of the keys " : "at most one of the keys ") +
                                 quoted_list(group);
    if (present.size() > 1) {
      std::string got;
      for (std::size_t k = 0; k < present.size(); ++k) {
        got += (k == 0 ? "" : k + 1 == present.size() ? " and " : ", ") + ("'" + present[k].first + "'");
      }
      fail({child_path(place.path, present[1].first), present[1].second}, expected, got + " together");
    }
    if (at_least_one && present.empty() && !has_default) fail(place, expected, "none of them");
  };
  for (const auto& group : schema.exactly_one_groups()) check(group, true);
  for (const auto& group : schema.at_most_one_groups()) check(group, false);
}

SettingsBuilder::Validator::Filled SettingsBuilder::Validator::fill_default(const ParameterSpec& spec,
                                                                            const Place& section_place) const {
  YAML::Node node;
  try {
    node = YAML::Load(spec.default_value);
  } catch (const YAML::Exception& error) {
    throw std::logic_error("default of '" + child_path(section_place.path, spec.name) + "' is not valid YAML: " +
                           error.what());
  }
  return fill(spec, node, {child_path(section_place.path, spec.name), section_place.where, true, false});
}

double SettingsBuilder::Validator::real(const YAML::Node& node, const Bounds& bounds, const Place& place,
                                        const std::string& expected) const {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) fail(place, expected, describe_found(node));
  if (!std::isfinite(value)) fail(place, "a finite real", describe_found(node));
  const bool above = !bounds.min || (bounds.min_inclusive ? value >= *bounds.min : value > *bounds.min);
  const bool below = !bounds.max || (bounds.max_inclusive ? value <= *bounds.max : value < *bounds.max);
  // A number out of range is shown as the number it is, not quoted like a misread word.
  if (!above || !below) fail(place, expected, node.Scalar());
  return value;
}

std::int64_t SettingsBuilder::Validator::integer(const YAML::Node& node, const Bounds& bounds,
                                                 const Place& place) const {
  const std::string expected = with_bounds("a whole number", bounds);
  std::int64_t value = 0;
  if (!node.IsScalar()) fail(place, expected, describe_found(node));
  if (!YAML::convert<std::int64_t>::decode(node, value)) {
    // Also take whole numbers written as reals (steps: 1e6): 2^63 bounds what int64 holds.
    double as_real = 0.0;
    constexpr double int64_limit = 9223372036854775808.0;
    if (!YAML::convert<double>::decode(node, as_real) || !std::isfinite(as_real) ||
        std::trunc(as_real) != as_real || std::fabs(as_real) >= int64_limit) {
      fail(place, expected, describe_found(node));
    }
    value = static_cast<std::int64_t>(as_real);
  }
  const auto real_value = static_cast<double>(value);
  const bool above = !bounds.min || (bounds.min_inclusive ? real_value >= *bounds.min : real_value > *bounds.min);
  const bool below = !bounds.max || (bounds.max_inclusive ? real_value <= *bounds.max : real_value < *bounds.max);
  if (!above || !below) fail(place, expected, node.Scalar());
  return value;
}

std::string SettingsBuilder::Validator::path(const YAML::Node& node, const Place& place) const {
  if (!node.IsScalar()) fail(place, "a file path", describe_found(node));
  const std::filesystem::path written(node.Scalar());
  if (written.empty()) return "";
  // Scene paths are relative to the scene file; a path typed in `--set` to where it was typed.
  const std::string base = place.from_override ? std::string() : builder_.base_dir_;
  if (written.is_relative() && !base.empty()) return (std::filesystem::path(base) / written).lexically_normal().string();
  return written.lexically_normal().string();
}

void SettingsBuilder::Validator::check_count(const ParameterSpec& spec, const YAML::Node& node,
                                             const Place& place) const {
  const std::size_t count = node.IsSequence() ? node.size() : 0;
  if (count < spec.min_items || (spec.max_items && count > *spec.max_items)) {
    fail(place, describe_expected(spec), node.IsSequence() ? describe_found(node) : "an empty list");
  }
}

std::vector<Settings> SettingsBuilder::Validator::section_list(const ParameterSpec& spec, const YAML::Node& node,
                                                               const Place& place, YAML::Node& resolved) const {
  std::vector<Settings> items;
  if (!node.IsSequence()) return items;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const YAML::Node item = node[k];
    const Place place_of_item = value_place(item, item_path(place.path, k), place, place.where);
    if (!item.IsMap()) fail(place_of_item, "a map", describe_found(item));
    std::shared_ptr<const ParameterSchema> schema = spec.section;
    if (!spec.variant_key.empty()) {
      const std::string kind_path = child_path(place_of_item.path, spec.variant_key);
      const YAML::Node kind = item[spec.variant_key];
      if (!kind.IsDefined()) {
        fail({kind_path, place_of_item.where}, "key '" + spec.variant_key + "' (one of " + quoted_list(spec.variants) + ")",
             "nothing");
      }
      const Place kind_place = value_place(kind, kind_path, place_of_item, place_of_item.where);
      const std::string name = kind.IsScalar() ? kind.Scalar() : std::string();
      if (!kind.IsScalar() || std::find(spec.variants.begin(), spec.variants.end(), name) == spec.variants.end()) {
        fail(kind_place, spec.variants.empty() ? "a known " + spec.variant_key + " (none are registered)"
                                               : "one of " + quoted_list(spec.variants),
             describe_found(kind) + (kind.IsScalar() ? did_you_mean(name, spec.variants) : ""));
      }
      if (spec.variant_schema) schema = spec.variant_schema(name);
    }
    if (!schema) throw std::logic_error("section list '" + place.path + "' has no schema for its items");
    items.push_back(section(item, *schema, place_of_item));
    resolved.push_back(items.back().resolved_);
  }
  return items;
}

SettingsBuilder::Validator::Filled SettingsBuilder::Validator::fill(const ParameterSpec& spec, const YAML::Node& node,
                                                                    const Place& place) const {
  Filled filled;
  filled.where = place.where;
  const std::string expected = describe_expected(spec);
  const auto sequence_of_reals = [&](const Bounds& bounds) {
    YAML::Node list = flow_sequence();
    for (std::size_t k = 0; k < node.size(); ++k) {
      const YAML::Node element = node[k];
      const Place element_place = value_place(element, item_path(place.path, k), place, place.where);
      list.push_back(format_real(real(element, bounds, element_place, with_bounds("a real", bounds))));
    }
    return list;
  };
  const auto require_list = [&]() {
    if (!node.IsSequence() && !node.IsNull()) fail(place, expected, describe_found(node));
    check_count(spec, node, place);
  };

  switch (spec.type) {
    case ParameterType::real:
      filled.resolved = YAML::Node(format_real(real(node, spec.bounds, place, expected)));
      break;
    case ParameterType::integer:
      filled.resolved = YAML::Node(std::to_string(integer(node, spec.bounds, place)));
      break;
    case ParameterType::boolean: {
      bool value = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) fail(place, expected, describe_found(node));
      filled.resolved = YAML::Node(value ? "true" : "false");
      break;
    }
    case ParameterType::text:
      if (!node.IsScalar()) fail(place, expected, describe_found(node));
      filled.resolved = YAML::Node(node.Scalar());
      break;
    case ParameterType::choice: {
      if (!node.IsScalar() || std::find(spec.choices.begin(), spec.choices.end(), node.Scalar()) == spec.choices.end()) {
        fail(place, expected, describe_found(node) + (node.IsScalar() ? did_you_mean(node.Scalar(), spec.choices) : ""));
      }
      filled.resolved = YAML::Node(node.Scalar());
      break;
    }
    case ParameterType::path:
      filled.resolved = YAML::Node(path(node, place));
      break;
    case ParameterType::path_list: {
      require_list();
      YAML::Node list = flow_sequence();
      for (std::size_t k = 0; node.IsSequence() && k < node.size(); ++k) {
        const Place item = value_place(node[k], item_path(place.path, k), place, place.where);
        list.push_back(path(node[k], item));
        filled.item_locations.push_back(item.where);
      }
      filled.resolved = list;
      break;
    }
    case ParameterType::vector3:
      if (!node.IsSequence() || node.size() != 3) fail(place, expected, describe_found(node));
      filled.resolved = sequence_of_reals(spec.bounds);
      break;
    case ParameterType::real_list:
      require_list();
      filled.resolved = node.IsSequence() ? sequence_of_reals(spec.bounds) : flow_sequence();
      break;
    case ParameterType::real_or_auto:
      if (node.IsScalar() && node.Scalar() == "auto") {
        filled.resolved = YAML::Node("auto");
      } else {
        filled.resolved = YAML::Node(format_real(real(node, spec.bounds, place, expected)));
      }
      break;
    case ParameterType::section: {
      if (!spec.section) throw std::logic_error("section '" + place.path + "' has no schema");
      filled.section = section(node, *spec.section, place);
      filled.resolved = filled.section->resolved_;
      break;
    }
    case ParameterType::section_list: {
      require_list();
      YAML::Node list(YAML::NodeType::Sequence);
      filled.items = section_list(spec, node, place, list);
      filled.resolved = list;
      break;
    }
  }
  return filled;
}

SettingsBuilder::SettingsBuilder(std::string file, std::string base_dir, std::vector<OverrideOrigin> overrides)
    : file_(std::move(file)), base_dir_(std::move(base_dir)), overrides_(std::move(overrides)) {}

Settings SettingsBuilder::build(const YAML::Node& node, const ParameterSchema& schema,
                                const std::string& key_path) const {
  const Validator validator(*this);
  const SourceLocation where =
      node.Mark().is_null() ? SourceLocation{file_, 0, 0} : SourceLocation{file_, node.Mark().line + 1, node.Mark().column + 1};
  return validator.section(node, schema, {key_path, where, false, false});
}

}  // namespace thicket
