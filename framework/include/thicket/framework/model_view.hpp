#pragma once
#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "thicket/framework/friction_law.hpp"

namespace thicket {

// What an observer may need to know of the model, told by the physics module (from its force
// terms and its flow, not from scene keys): PhysicsModule::model(), RunInfo::model and
// SnapshotView::model(). It is fixed for the life of the module.
struct ModelView {
  double shear_rate = 0.0;  // gdot of the imposed simple shear; 0: no flow
  // eta_f: stresses in units of eta_f gdot use it (fluid.viscosity; a dry model has one too).
  double fluid_viscosity = 1.0;
  // A term models the suspending fluid (drag, lubrication): the stress has the fluid's parts.
  bool hydrodynamic = false;
  // The Coulomb law of the term that owns the contacts (the `contact` term), with mu = 0 when it
  // is frictionless; nullopt when no term owns contacts.
  std::optional<FrictionLaw> friction;
  // The names of the force terms, in the order the module sums them (the registry's: the
  // built-in terms, then the plugins').
  std::vector<std::string> force_terms;

  [[nodiscard]] bool has_force_term(std::string_view name) const {
    return std::find(force_terms.begin(), force_terms.end(), name) != force_terms.end();
  }
};

}  // namespace thicket
