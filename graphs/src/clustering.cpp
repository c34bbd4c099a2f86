#include "thicket/graphs/clustering.hpp"

#include <algorithm>
#include <vector>

namespace thicket::graphs {

template <class Network>
Clustering clustering(const Network& network) {
  const std::size_t n = boost::num_vertices(network);
  std::vector<std::vector<std::size_t>> neighbours(n);
  for (std::size_t u = 0; u < n; ++u) {
    for (const auto v : boost::make_iterator_range(boost::adjacent_vertices(u, network)))
      if (v != u) neighbours[u].push_back(v);
    std::sort(neighbours[u].begin(), neighbours[u].end());
    neighbours[u].erase(std::unique(neighbours[u].begin(), neighbours[u].end()), neighbours[u].end());
  }
  Clustering result;
  std::size_t corners = 0;  // each triangle is seen from its three corners
  double local_sum = 0.0;
  for (std::size_t u = 0; u < n; ++u) {
    const std::vector<std::size_t>& around = neighbours[u];
    const std::size_t k = around.size();
    if (k < 2) continue;
    std::size_t linked_pairs = 0;
    for (std::size_t a = 0; a < k; ++a)
      for (std::size_t b = a + 1; b < k; ++b)
        if (std::binary_search(neighbours[around[a]].begin(), neighbours[around[a]].end(), around[b])) ++linked_pairs;
    const std::size_t pairs = k * (k - 1) / 2;
    corners += linked_pairs;
    result.connected_triples += pairs;
    local_sum += static_cast<double>(linked_pairs) / static_cast<double>(pairs);
    ++result.grains_with_local;
  }
  result.triangles = corners / 3;
  if (result.connected_triples > 0)
    result.global = static_cast<double>(corners) / static_cast<double>(result.connected_triples);
  if (result.grains_with_local > 0) result.mean_local = local_sum / static_cast<double>(result.grains_with_local);
  return result;
}

template Clustering clustering(const ForceNetwork&);
template Clustering clustering(const ForceSubnetwork&);

}  // namespace thicket::graphs
