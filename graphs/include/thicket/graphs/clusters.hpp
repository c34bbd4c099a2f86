#pragma once
#include <cstddef>
#include <map>
#include <vector>

#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

// Connected components: the component index of each grain (in vertex order) and their count.
struct ComponentLabels {
  std::vector<std::size_t> of_grain;
  std::size_t count = 0;
};

struct ClusterStatistics {
  std::vector<std::size_t> cluster_sizes;  // components of two or more grains, largest first
  std::size_t rattlers = 0;                // grains alone in their component (no contact here)
  std::size_t grains = 0;                  // all grains, rattlers included
  double largest_cluster_fraction = 0.0;   // largest cluster / all grains; 0 without a cluster
};

// Network: ForceNetwork or ForceSubnetwork (the two instantiations compiled in the library).
template <class Network>
[[nodiscard]] ComponentLabels connected_components(const Network& network);

template <class Network>
[[nodiscard]] ClusterStatistics cluster_statistics(const Network& network);

// n(s): how many clusters have s grains (s >= 2).
[[nodiscard]] std::map<std::size_t, std::size_t> cluster_size_distribution(const ClusterStatistics& statistics);

}  // namespace thicket::graphs
