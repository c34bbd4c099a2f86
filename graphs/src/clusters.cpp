#include "thicket/graphs/clusters.hpp"

#include <algorithm>
#include <functional>

#include <boost/graph/connected_components.hpp>

namespace thicket::graphs {

template <class Network>
ComponentLabels connected_components(const Network& network) {
  ComponentLabels labels;
  labels.of_grain.resize(boost::num_vertices(network));
  labels.count = static_cast<std::size_t>(boost::connected_components(
      network, boost::make_iterator_property_map(labels.of_grain.begin(), boost::get(boost::vertex_index, network))));
  return labels;
}

template <class Network>
ClusterStatistics cluster_statistics(const Network& network) {
  const ComponentLabels labels = connected_components(network);
  std::vector<std::size_t> sizes(labels.count, 0);
  for (const std::size_t label : labels.of_grain) ++sizes[label];
  ClusterStatistics statistics;
  statistics.grains = labels.of_grain.size();
  statistics.rattlers = static_cast<std::size_t>(std::count(sizes.begin(), sizes.end(), std::size_t{1}));
  std::erase_if(sizes, [](std::size_t s) { return s < 2; });
  std::sort(sizes.begin(), sizes.end(), std::greater<>());
  if (!sizes.empty())
    statistics.largest_cluster_fraction = static_cast<double>(sizes.front()) / static_cast<double>(statistics.grains);
  statistics.cluster_sizes = std::move(sizes);
  return statistics;
}

std::map<std::size_t, std::size_t> cluster_size_distribution(const ClusterStatistics& statistics) {
  std::map<std::size_t, std::size_t> count_of_size;
  for (const std::size_t s : statistics.cluster_sizes) ++count_of_size[s];
  return count_of_size;
}

template ComponentLabels connected_components(const ForceNetwork&);
template ComponentLabels connected_components(const ForceSubnetwork&);
template ClusterStatistics cluster_statistics(const ForceNetwork&);
template ClusterStatistics cluster_statistics(const ForceSubnetwork&);

}  // namespace thicket::graphs
