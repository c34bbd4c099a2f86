#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "thicket/graphs/force_network.hpp"
#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

// The default set of analyses of one (sub)network, as the force_network observer records them
// and `thicket graph --stats` prints them (definitions: docs/force-networks.md).
struct NetworkStatistics {
  std::size_t edges = 0;                // contacts in the (sub)network
  std::size_t vertices_in_contact = 0;  // grains with at least one of those contacts
  std::size_t components = 0;           // clusters of two or more grains
  double largest_cluster_fraction = 0.0;
  std::size_t triangles = 0;
  double clustering = 0.0;              // global clustering coefficient (transitivity)
  std::size_t cycle_rank = 0;           // E - V + C
  std::size_t max_core = 0;             // largest k with a non-empty k-core
  std::array<bool, 3> percolates{false, false, false};  // a cluster wraps the box along x, y, z

  // The scalars by name, in a fixed order (percolation as 0/1), for series and summaries.
  [[nodiscard]] std::vector<std::pair<std::string, double>> named_values() const;
};

// Network: ForceNetwork or ForceSubnetwork.
template <class Network>
[[nodiscard]] NetworkStatistics network_statistics(const Network& network);

// The named subnetworks: all, strong (theta > 1), weak (theta <= 1), frictional, sliding.
[[nodiscard]] const std::vector<std::string>& subnetwork_names();
// The view of `network` that `name` names (throws std::invalid_argument for an unknown name).
[[nodiscard]] ForceSubnetwork named_subnetwork(const ForceNetwork& network, const std::string& name);

}  // namespace thicket::graphs
