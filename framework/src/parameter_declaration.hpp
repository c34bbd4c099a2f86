#pragma once
// Internal to thicket::framework: short ways to declare the framework's own parameters.
// (Observers use designated initializers instead; cmake/ThicketWarnings.cmake turns off GCC's
// -Wmissing-field-initializers for them. Either form declares the same ParameterSpec.)
#include <string>
#include <utility>

#include "thicket/framework/parameter_schema.hpp"

namespace thicket {

inline ParameterSpec declare(std::string name, ParameterType type, std::string doc) {
  ParameterSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.doc = std::move(doc);
  return spec;
}

inline ParameterSpec with_default(ParameterSpec spec, std::string default_value) {
  spec.default_value = std::move(default_value);
  return spec;
}

inline ParameterSpec required(ParameterSpec spec) {
  spec.required = true;
  return spec;
}

inline ParameterSpec bounded(ParameterSpec spec, double min, bool min_inclusive) {
  spec.bounds.min = min;
  spec.bounds.min_inclusive = min_inclusive;
  return spec;
}

inline ParameterSpec of_section(ParameterSpec spec, std::shared_ptr<const ParameterSchema> section) {
  spec.section = std::move(section);
  return spec;
}

}  // namespace thicket
