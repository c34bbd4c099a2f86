#pragma once
#include "thicket/framework/registry.hpp"

namespace thicket::physics {

// Declares the physics module's scene keys (particles, box, volume_fraction, fluid, flow,
// integrator), its force terms (contact, drag, lubrication), the checks across those keys, and the factory
// building a DemModule from a validated scene.
void register_components(thicket::Registry& registry);

}  // namespace thicket::physics
