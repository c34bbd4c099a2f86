#pragma once
#include <cstddef>
#include <vector>

#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

// Core number of each grain (vertex order): the largest k such that the grain belongs to the
// k-core, the maximal subgraph where every grain has at least k contacts (Seidman 1983),
// computed by Boost's O(E) peeling (Batagelj & Zaversnik 2003). Network: ForceNetwork or
// ForceSubnetwork.
template <class Network>
[[nodiscard]] std::vector<std::size_t> core_numbers(const Network& network);

}  // namespace thicket::graphs
