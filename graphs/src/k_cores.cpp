#include "thicket/graphs/k_cores.hpp"

#include <boost/graph/core_numbers.hpp>

namespace thicket::graphs {

template <class Network>
std::vector<std::size_t> core_numbers(const Network& network) {
  std::vector<std::size_t> core(boost::num_vertices(network), 0);
  boost::core_numbers(network, boost::make_iterator_property_map(core.begin(), boost::get(boost::vertex_index, network)));
  return core;
}

template std::vector<std::size_t> core_numbers(const ForceNetwork&);
template std::vector<std::size_t> core_numbers(const ForceSubnetwork&);

}  // namespace thicket::graphs
