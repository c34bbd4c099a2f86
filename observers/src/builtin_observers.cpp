#include "thicket/observers/builtin_observers.hpp"

#include "thicket/observers/coordination_observer.hpp"
#include "thicket/observers/force_network_observer.hpp"
#include "thicket/observers/force_distribution_observer.hpp"
#include "thicket/observers/mobilization_observer.hpp"
#include "thicket/observers/rheology_observer.hpp"

namespace thicket::observers {

void register_builtin_observers(Registry& registry) {
  registry.add_observer(RheologyObserver::info(),
                        [](const Settings& p) { return std::make_unique<RheologyObserver>(p); });
  registry.add_observer(CoordinationObserver::info(),
                        [](const Settings& p) { return std::make_unique<CoordinationObserver>(p); });
  registry.add_observer(ForceDistributionObserver::info(),
                        [](const Settings& p) { return std::make_unique<ForceDistributionObserver>(p); });
  registry.add_observer(MobilizationObserver::info(),
                        [](const Settings& p) { return std::make_unique<MobilizationObserver>(p); });
  registry.add_observer(ForceNetworkObserver::info(),
                        [](const Settings& p) { return std::make_unique<ForceNetworkObserver>(p); });
}

}  // namespace thicket::observers
