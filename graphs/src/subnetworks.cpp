#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

bool ContactCriterion::keeps(const Contact& contact) const {
  if (!(contact.theta > theta_above && contact.theta <= theta_at_most)) return false;
  switch (contact.state) {
    case ContactState::frictionless: return frictionless;
    case ContactState::sticking: return sticking;
    case ContactState::sliding: return sliding;
  }
  return false;
}

ForceSubnetwork subnetwork(const ForceNetwork& network, ContactCriterion criterion) {
  return ForceSubnetwork(network, ContactFilter(network, criterion));
}

ForceSubnetwork strong_network(const ForceNetwork& network) {
  return subnetwork(network, {.theta_above = 1.0});
}

ForceSubnetwork weak_network(const ForceNetwork& network) {
  return subnetwork(network, {.theta_at_most = 1.0});
}

ForceSubnetwork frictional_network(const ForceNetwork& network) {
  return subnetwork(network, {.frictionless = false});
}

ForceSubnetwork sliding_network(const ForceNetwork& network) {
  return subnetwork(network, {.frictionless = false, .sticking = false});
}

ForceSubnetwork network_above(const ForceNetwork& network, double theta_threshold) {
  return subnetwork(network, {.theta_above = theta_threshold});
}

}  // namespace thicket::graphs
