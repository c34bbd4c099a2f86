#pragma once
#include <cstddef>

#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

// Cycle rank (cyclomatic number) E - V + C, C counting rattlers as components: the number of
// independent cycles. Network: ForceNetwork or ForceSubnetwork.
template <class Network>
[[nodiscard]] std::size_t cycle_rank(const Network& network);

}  // namespace thicket::graphs
