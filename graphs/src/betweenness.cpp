#include "thicket/graphs/betweenness.hpp"

#include <boost/graph/betweenness_centrality.hpp>

namespace thicket::graphs {

template <class Network>
std::vector<double> betweenness_centrality(const Network& network) {
  std::vector<double> centrality(boost::num_vertices(network), 0.0);
  // Boost already halves the ordered-pair sum for undirected graphs.
  boost::brandes_betweenness_centrality(
      network, boost::make_iterator_property_map(centrality.begin(), boost::get(boost::vertex_index, network)));
  return centrality;
}

template std::vector<double> betweenness_centrality(const ForceNetwork&);
template std::vector<double> betweenness_centrality(const ForceSubnetwork&);

}  // namespace thicket::graphs
