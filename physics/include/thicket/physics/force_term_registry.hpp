#pragma once
// Force terms are components like observers: each registers its parameters (a schema, usually
// from a ParameterBinding of its parameter struct) and a factory, and the DEM module builds the
// terms a scene names under `forces:` through the registry, built-in and plugin terms alike
// (docs/writing-a-force.md).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "thicket/framework/registry.hpp"
#include "thicket/framework/settings.hpp"
#include "thicket/physics/force_term.hpp"
#include "thicket/physics/particle_system.hpp"

namespace thicket::physics {

// What a term's factory may use besides its own parameters: the model around it, as the DEM
// module has resolved it. (A term reads no other component's scene keys.)
struct ForceTermSetup {
  const ParticleSystem& particles;  // the run's spheres: radii, masses, species (e.g. for a reach)
  double fluid_viscosity = 1.0;     // eta_f, fluid.viscosity
  double shear_rate = 0.0;          // gdot of the imposed flow
  // The observers' earliest warm-up (after.strain; nullopt without observers): until then a
  // rule may still change the model (`stiffness: auto`), after it the observers average.
  std::optional<double> observers_warm_up;
  // Facts the factory adds about how it built the term (reported before the run and stored).
  std::vector<std::pair<std::string, std::string>>& facts;
};

// Builds the term from its validated section (forces.<name>). Semantic errors of its own keys
// are ConfigErrors through parameters.fail(), located at the key.
using ForceTermFactory =
    std::function<std::unique_ptr<ForceTerm>(const Settings& parameters, ForceTermSetup& setup)>;

// The factory as the registry keeps it (an opaque ComponentBuilder to the framework).
class ForceTermBuilder final : public ComponentBuilder {
 public:
  explicit ForceTermBuilder(ForceTermFactory factory) : factory_(std::move(factory)) {}
  [[nodiscard]] std::unique_ptr<ForceTerm> build(const Settings& parameters, ForceTermSetup& setup) const {
    return factory_(parameters, setup);
  }

 private:
  ForceTermFactory factory_;
};

// Registers a force term under forces.<info.name>: built-ins (register_components) and plugins
// (their thicket_plugin_register) alike. Throws std::invalid_argument for a name taken.
void add_force_term(Registry& registry, ComponentInfo info, ForceTermFactory factory);

// The terms the scene's `forces` section names, built in the registry's order (built-ins, then
// plugins), which is the order the module sums them in. A ConfigError at forces.<name> for a
// term registered without a factory, or whose factory fails.
[[nodiscard]] std::vector<std::unique_ptr<ForceTerm>> build_force_terms(const Settings& forces, const Registry& registry,
                                                                        ForceTermSetup& setup);

}  // namespace thicket::physics
