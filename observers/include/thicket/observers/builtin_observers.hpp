#pragma once
#include "thicket/framework/registry.hpp"

namespace thicket::observers {

// Adds the built-in observers (rheology, coordination, ...) to a run's registry.
void register_builtin_observers(Registry& registry);

}  // namespace thicket::observers
