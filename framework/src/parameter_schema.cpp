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
