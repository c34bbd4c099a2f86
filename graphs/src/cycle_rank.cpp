#include "thicket/graphs/cycle_rank.hpp"

#include "thicket/graphs/clusters.hpp"

namespace thicket::graphs {

template <class Network>
std::size_t cycle_rank(const Network& network) {
  const std::size_t edges = contact_count(network);
  const auto vertices = static_cast<std::size_t>(boost::num_vertices(network));
  // E + C >= V always (a spanning forest has V - C edges), so this never underflows.
  return edges + connected_components(network).count - vertices;
}

template std::size_t cycle_rank(const ForceNetwork&);
template std::size_t cycle_rank(const ForceSubnetwork&);

}  // namespace thicket::graphs
