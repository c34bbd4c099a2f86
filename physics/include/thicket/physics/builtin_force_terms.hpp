#pragma once
// The DEM's own force terms, registered as any plugin's would be (force_term_registry.hpp):
// `contact`, `drag`, `lubrication`. Each term's parameters are one struct whose member
// initialisers are the defaults, bound to its keys once (parameter_binding.hpp).
#include <optional>

#include "thicket/framework/parameter_binding.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/physics/contact_force.hpp"
#include "thicket/physics/lubrication_force.hpp"
#include "thicket/physics/stiffness_rule.hpp"

namespace thicket::physics {

// forces.contact.auto_stiffness: the rule's settings, and the strain it holds k_n from.
struct AutoStiffnessParameters : StiffnessRuleSettings {
  std::optional<double> until;  // default: the observers' earliest warm-up
};

// forces.contact: the contact law, and how the scene gives its stiffness and dashpot.
struct ContactTermParameters : ContactParameters {
  bool stiffness_is_auto = false;                        // stiffness: auto
  std::optional<AutoStiffnessParameters> auto_stiffness;  // its rule
  std::optional<double> restitution;                     // the dashpot as a restitution e
};

[[nodiscard]] ParameterBinding<AutoStiffnessParameters> auto_stiffness_binding();
[[nodiscard]] ParameterBinding<ContactTermParameters> contact_binding();
// forces.lubrication (the viscosity is the fluid's, fluid.viscosity, not a key of the term).
[[nodiscard]] ParameterBinding<LubricationParameters> lubrication_binding();

// The strain until which `stiffness: auto` adapts (`rule` is forces.contact.auto_stiffness):
// its `until`, else the observers' earliest warm-up, infinite without observers; a ConfigError
// at `until` when an observer starts at once.
[[nodiscard]] double auto_stiffness_until(const Settings& rule, std::optional<double> observers_warm_up);

// Registers contact, drag and lubrication, in that order (the order the module sums them in).
void register_builtin_force_terms(Registry& registry);

}  // namespace thicket::physics
