#pragma once
#include <cstddef>
#include <iterator>
#include <limits>

#include <boost/graph/filtered_graph.hpp>

#include "thicket/graphs/force_network.hpp"

namespace thicket::graphs {

// Which contacts a subnetwork keeps: theta in (theta_above, theta_at_most] and a state allowed.
struct ContactCriterion {
  double theta_above = -std::numeric_limits<double>::infinity();
  double theta_at_most = std::numeric_limits<double>::infinity();
  bool frictionless = true;
  bool sticking = true;
  bool sliding = true;

  [[nodiscard]] bool keeps(const Contact& contact) const;
};

// Edge predicate of a filtered_graph: reads the contact through the network it views. Default
// constructible because boost::filtered_graph requires it; a default filter must not be called.
class ContactFilter {
 public:
  ContactFilter() = default;
  ContactFilter(const ForceNetwork& network, ContactCriterion criterion)
      : network_(&network), criterion_(criterion) {}
  [[nodiscard]] bool operator()(const ForceNetwork::edge_descriptor& edge) const {
    return criterion_.keeps((*network_)[edge]);
  }

 private:
  const ForceNetwork* network_ = nullptr;
  ContactCriterion criterion_;
};

// A view of a ForceNetwork with every grain and only the contacts a criterion keeps; it shares
// the network's vertices and edge descriptors and must not outlive it.
using ForceSubnetwork = boost::filtered_graph<ForceNetwork, ContactFilter>;

// Number of contacts in a network or a view. boost::num_edges on a filtered_graph returns the
// underlying graph's count (documented Boost behaviour), so views must count by iterating.
template <class Network>
[[nodiscard]] std::size_t contact_count(const Network& network) {
  const auto [first, last] = boost::edges(network);
  return static_cast<std::size_t>(std::distance(first, last));
}

[[nodiscard]] ForceSubnetwork subnetwork(const ForceNetwork& network, ContactCriterion criterion);
// Radjai et al. 1998: the strong network carries the forces above the mean (theta > 1)...
[[nodiscard]] ForceSubnetwork strong_network(const ForceNetwork& network);
// ...and the weak network the rest (theta <= 1).
[[nodiscard]] ForceSubnetwork weak_network(const ForceNetwork& network);
// Contacts with friction active (sticking or sliding).
[[nodiscard]] ForceSubnetwork frictional_network(const ForceNetwork& network);
// Contacts at the Coulomb cap.
[[nodiscard]] ForceSubnetwork sliding_network(const ForceNetwork& network);
// Contacts with theta > threshold.
[[nodiscard]] ForceSubnetwork network_above(const ForceNetwork& network, double theta_threshold);

}  // namespace thicket::graphs
