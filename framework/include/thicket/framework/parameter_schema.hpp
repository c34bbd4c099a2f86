#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <string>
#include <vector>

namespace thicket {

class ParameterSchema;

enum class ParameterType {
  real,          // a finite floating-point number
  integer,       // a whole number (YAML int)
  boolean,       // true | false
  text,          // any string
  choice,        // one string of `choices`
  path,          // a file path, relative paths resolved against the scene file's folder
  path_list,     // a list of such paths (plugins)
  vector3,       // [x, y, z] of reals
  real_list,     // [r0, r1, ...] of reals (bounds apply to each element)
  real_or_auto,  // a real, or the word `auto`
  section,       // a map validated by `section`
  section_list,  // a list of maps, each validated by `section`, or chosen by `variant_key`
};

[[nodiscard]] std::string to_string(ParameterType type);

struct Bounds {
  std::optional<double> min;
  std::optional<double> max;
  bool min_inclusive = true;
  bool max_inclusive = true;
};

// One declared parameter: the single source for validation, `thicket list` and the
// generated docs/config-reference.md.
struct ParameterSpec {
  std::string name;
  ParameterType type = ParameterType::real;
  std::string doc;
  // The default as YAML text ("1e4", "auto", "[1, 1.4]"); empty = no default.
  std::string default_value;
  bool required = false;
  Bounds bounds;
  std::vector<std::string> choices;                // for `choice`
  std::shared_ptr<const ParameterSchema> section;  // for `section` and `section_list`
  // For a `section_list` whose items are of different kinds (observers): the key naming the
  // kind, the allowed kinds, and the schema of each.
  std::string variant_key;
  std::vector<std::string> variants;
  std::function<std::shared_ptr<const ParameterSchema>(const std::string&)> variant_schema;
  std::size_t min_items = 0;                       // for lists
  std::optional<std::size_t> max_items;

  // Chained after declare(): `declare("gap_min", ParameterType::real, "...").defaults_to("1e-3")
  // .greater_than(0.0).less_than(1.0)`. Each returns the spec it changed.
  ParameterSpec& defaults_to(std::string yaml) &;
  ParameterSpec&& defaults_to(std::string yaml) && { return std::move(defaults_to(std::move(yaml))); }
  // Must be written in the scene (and so has no default).
  ParameterSpec& is_required() &;
  ParameterSpec&& is_required() && { return std::move(is_required()); }
  ParameterSpec& greater_than(double min) &;
  ParameterSpec&& greater_than(double min) && { return std::move(greater_than(min)); }
  ParameterSpec& at_least(double min) &;
  ParameterSpec&& at_least(double min) && { return std::move(at_least(min)); }
  ParameterSpec& less_than(double max) &;
  ParameterSpec&& less_than(double max) && { return std::move(less_than(max)); }
  ParameterSpec& at_most(double max) &;
  ParameterSpec&& at_most(double max) && { return std::move(at_most(max)); }
  // For `choice`: the allowed words.
  ParameterSpec& one_of(std::vector<std::string> words) &;
  ParameterSpec&& one_of(std::vector<std::string> words) && { return std::move(one_of(std::move(words))); }
  // For `section` and `section_list`: the schema of the map(s).
  ParameterSpec& of(std::shared_ptr<const ParameterSchema> schema) &;
  ParameterSpec&& of(std::shared_ptr<const ParameterSchema> schema) && { return std::move(of(std::move(schema))); }
  // For lists: how many items.
  ParameterSpec& with_items(std::size_t min, std::optional<std::size_t> max = std::nullopt) &;
  ParameterSpec&& with_items(std::size_t min, std::optional<std::size_t> max = std::nullopt) && {
    return std::move(with_items(min, max));
  }
};

// The one way to declare a parameter (the framework, the physics, the observers and plugins all
// use it): its name, type and one-line doc, then the chained properties above. A component
// whose parameters fill a typed struct binds them with ParameterBinding (parameter_binding.hpp),
// which takes each default from the struct.
[[nodiscard]] ParameterSpec declare(std::string name, ParameterType type, std::string doc);

// The declared parameters of one component (a force term, an observer, a scene section).
class ParameterSchema {
 public:
  ParameterSchema(std::string name, std::string doc) : name_(std::move(name)), doc_(std::move(doc)) {}

  ParameterSchema& add(ParameterSpec spec);
  // Exactly one of these keys must be present (e.g. particles: count | explicit | from).
  ParameterSchema& exactly_one_of(std::vector<std::string> keys);
  // At most one of these keys may be present.
  ParameterSchema& at_most_one_of(std::vector<std::string> keys);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& doc() const { return doc_; }
  [[nodiscard]] const std::vector<ParameterSpec>& parameters() const { return parameters_; }
  [[nodiscard]] const ParameterSpec* find(const std::string& key) const;
  [[nodiscard]] const std::vector<std::vector<std::string>>& exactly_one_groups() const { return exactly_one_; }
  [[nodiscard]] const std::vector<std::vector<std::string>>& at_most_one_groups() const { return at_most_one_; }

 private:
  std::string name_;
  std::string doc_;
  std::vector<ParameterSpec> parameters_;
  std::vector<std::vector<std::string>> exactly_one_;
  std::vector<std::vector<std::string>> at_most_one_;
};

}  // namespace thicket
