#pragma once
#include <vector>

#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

// Betweenness centrality of each grain (vertex order): the sum over unordered pairs {s, t} of
// other grains of the fraction of shortest contact paths (hop count) from s to t through it
// (Freeman 1977), by Brandes' algorithm (2001) in Boost. Not normalized: divide by
// (V-1)(V-2)/2 for NetworkX's normalized value. Network: ForceNetwork or ForceSubnetwork.
template <class Network>
[[nodiscard]] std::vector<double> betweenness_centrality(const Network& network);

}  // namespace thicket::graphs
