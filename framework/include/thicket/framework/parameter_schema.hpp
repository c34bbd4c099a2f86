#pragma once
#include <functional>
#include <memory>
#include <optional>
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
};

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
