#include "thicket/framework/parameter_schema.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace thicket {

std::string to_string(ParameterType type) {
  switch (type) {
    case ParameterType::real: return "real";
    case ParameterType::integer: return "integer";
    case ParameterType::boolean: return "boolean";
    case ParameterType::text: return "text";
    case ParameterType::choice: return "choice";
    case ParameterType::path: return "path";
    case ParameterType::path_list: return "path_list";
    case ParameterType::vector3: return "vector3";
    case ParameterType::real_list: return "real_list";
    case ParameterType::real_or_auto: return "real_or_auto";
    case ParameterType::section: return "section";
    case ParameterType::section_list: return "section_list";
  }
  return "unknown";
}

ParameterSpec declare(std::string name, ParameterType type, std::string doc) {
  ParameterSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.doc = std::move(doc);
  return spec;
}

ParameterSpec& ParameterSpec::defaults_to(std::string yaml) & {
  default_value = std::move(yaml);
  return *this;
}

ParameterSpec& ParameterSpec::is_required() & {
  required = true;
  default_value.clear();
  return *this;
}

ParameterSpec& ParameterSpec::greater_than(double min) & {
  bounds.min = min;
  bounds.min_inclusive = false;
  return *this;
}

ParameterSpec& ParameterSpec::at_least(double min) & {
  bounds.min = min;
  bounds.min_inclusive = true;
  return *this;
}

ParameterSpec& ParameterSpec::less_than(double max) & {
  bounds.max = max;
  bounds.max_inclusive = false;
  return *this;
}

ParameterSpec& ParameterSpec::at_most(double max) & {
  bounds.max = max;
  bounds.max_inclusive = true;
  return *this;
}

ParameterSpec& ParameterSpec::one_of(std::vector<std::string> words) & {
  choices = std::move(words);
  return *this;
}

ParameterSpec& ParameterSpec::of(std::shared_ptr<const ParameterSchema> schema) & {
  section = std::move(schema);
  return *this;
}

ParameterSpec& ParameterSpec::with_items(std::size_t min, std::optional<std::size_t> max) & {
  min_items = min;
  max_items = max;
  return *this;
}

ParameterSchema& ParameterSchema::add(ParameterSpec spec) {
  // A duplicate would make one declaration silently shadow the other in validation and docs.
  if (find(spec.name) != nullptr) {
    throw std::invalid_argument("parameter '" + spec.name + "' declared twice in '" + name_ + "'");
  }
  if (spec.name.empty()) throw std::invalid_argument("parameter without a name in '" + name_ + "'");
  parameters_.push_back(std::move(spec));
  return *this;
}

ParameterSchema& ParameterSchema::exactly_one_of(std::vector<std::string> keys) {
  exactly_one_.push_back(std::move(keys));
  return *this;
}

ParameterSchema& ParameterSchema::at_most_one_of(std::vector<std::string> keys) {
  at_most_one_.push_back(std::move(keys));
  return *this;
}

const ParameterSpec* ParameterSchema::find(const std::string& key) const {
  const auto found = std::find_if(parameters_.begin(), parameters_.end(),
                                  [&](const ParameterSpec& spec) { return spec.name == key; });
  return found == parameters_.end() ? nullptr : &*found;
}

}  // namespace thicket
