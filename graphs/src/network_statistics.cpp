#include "thicket/graphs/network_statistics.hpp"

#include <algorithm>
#include <stdexcept>

#include "thicket/graphs/clustering.hpp"
#include "thicket/graphs/clusters.hpp"
#include "thicket/graphs/cycle_rank.hpp"
#include "thicket/graphs/k_cores.hpp"
#include "thicket/graphs/percolation.hpp"

namespace thicket::graphs {

std::vector<std::pair<std::string, double>> NetworkStatistics::named_values() const {
  return {{"edges", static_cast<double>(edges)},
          {"vertices_in_contact", static_cast<double>(vertices_in_contact)},
          {"components", static_cast<double>(components)},
          {"largest_cluster_fraction", largest_cluster_fraction},
          {"triangles", static_cast<double>(triangles)},
          {"clustering", clustering},
          {"cycle_rank", static_cast<double>(cycle_rank)},
          {"max_core", static_cast<double>(max_core)},
          {"percolates_x", percolates[0] ? 1.0 : 0.0},
          {"percolates_y", percolates[1] ? 1.0 : 0.0},
          {"percolates_z", percolates[2] ? 1.0 : 0.0}};
}

template <class Network>
NetworkStatistics network_statistics(const Network& network) {
  NetworkStatistics s;
  s.edges = contact_count(network);
  for (auto [v, end] = boost::vertices(network); v != end; ++v) {
    if (boost::out_degree(*v, network) > 0) ++s.vertices_in_contact;
  }
  const ClusterStatistics clusters = cluster_statistics(network);
  s.components = clusters.cluster_sizes.size();
  s.largest_cluster_fraction = clusters.largest_cluster_fraction;
  const Clustering c = clustering(network);
  s.triangles = c.triangles;
  s.clustering = c.global;
  s.cycle_rank = graphs::cycle_rank(network);
  const std::vector<std::size_t> cores = core_numbers(network);
  s.max_core = cores.empty() ? 0 : *std::max_element(cores.begin(), cores.end());
  s.percolates = percolating_axes(network);
  return s;
}

template NetworkStatistics network_statistics(const ForceNetwork&);
template NetworkStatistics network_statistics(const ForceSubnetwork&);

const std::vector<std::string>& subnetwork_names() {
  static const std::vector<std::string> names{"all", "strong", "weak", "frictional", "sliding"};
  return names;
}

ForceSubnetwork named_subnetwork(const ForceNetwork& network, const std::string& name) {
  if (name == "all") return subnetwork(network, ContactCriterion{});
  if (name == "strong") return strong_network(network);
  if (name == "weak") return weak_network(network);
  if (name == "frictional") return frictional_network(network);
  if (name == "sliding") return sliding_network(network);
  throw std::invalid_argument("unknown subnetwork '" + name + "' (all, strong, weak, frictional, sliding)");
}

}  // namespace thicket::graphs
