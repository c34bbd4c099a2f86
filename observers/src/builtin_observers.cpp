#include "thicket/observers/builtin_observers.hpp"

#include "thicket/observers/coordination_observer.hpp"
#include "thicket/observers/rheology_observer.hpp"

namespace thicket::observers {

void register_builtin_observers(Registry& registry) {
  registry.add_observer(RheologyObserver::info(),
                        [](const Settings& p) { return std::make_unique<RheologyObserver>(p); });
  registry.add_observer(CoordinationObserver::info(),
                        [](const Settings& p) { return std::make_unique<CoordinationObserver>(p); });
}

}  // namespace thicket::observers
