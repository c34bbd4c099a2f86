#include "thicket/physics/force_term_registry.hpp"

#include <stdexcept>

#include "thicket/framework/config_error.hpp"

namespace thicket::physics {

void add_force_term(Registry& registry, ComponentInfo info, ForceTermFactory factory) {
  // A term's stress is reported under its name beside the module's own parts (StressParts).
  for (const char* part : {"total", "stresslet", "solvent", "kinetic"}) {
    if (info.name == part) {
      throw std::invalid_argument("force term '" + info.name + "': the name of a stress part, not available to a term");
    }
  }
  if (!factory) throw std::invalid_argument("force term '" + info.name + "' registered without a factory");
  registry.add_force_term(std::move(info), std::make_shared<const ForceTermBuilder>(std::move(factory)));
}

std::vector<std::unique_ptr<ForceTerm>> build_force_terms(const Settings& forces, const Registry& registry,
                                                          ForceTermSetup& setup) {
  std::vector<std::unique_ptr<ForceTerm>> terms;
  for (const ComponentInfo& info : registry.force_terms()) {
    if (!forces.has(info.name)) continue;
    const auto* builder = dynamic_cast<const ForceTermBuilder*>(registry.force_term_builder(info.name));
    if (builder == nullptr) {
      forces.fail(info.name, "a force term this physics module can build (one registered with a factory)",
                  "'" + info.name + "', declared without one");
    }
    std::unique_ptr<ForceTerm> term = builder->build(forces.section(info.name), setup);
    if (!term) forces.fail(info.name, "a force term", "a factory that built nothing for '" + info.name + "'");
    terms.push_back(std::move(term));
  }
  return terms;
}

}  // namespace thicket::physics
