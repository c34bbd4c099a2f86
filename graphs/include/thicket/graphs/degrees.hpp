#pragma once
#include <cstddef>
#include <vector>

#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

// Entry k: how many grains have k contacts in this (sub)network (a self-contact counts twice,
// as in Boost's undirected degree). Network: ForceNetwork or ForceSubnetwork.
template <class Network>
[[nodiscard]] std::vector<std::size_t> degree_histogram(const Network& network);

}  // namespace thicket::graphs
