#pragma once
#include <cstddef>

#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

// Triangles and clustering coefficients of the simple graph under the network: parallel contacts
// (two images of the same pair) count once and self-contacts not at all (Newman 2010, ch. 7.9).
struct Clustering {
  std::size_t triangles = 0;
  std::size_t connected_triples = 0;  // sum over grains of k(k-1)/2, k distinct neighbours
  double global = 0.0;      // transitivity C = 3 triangles / connected triples (0 without triples)
  double mean_local = 0.0;  // mean of C_i = t_i / (k_i(k_i-1)/2) over grains with k_i >= 2
  std::size_t grains_with_local = 0;  // how many grains that mean is over
};

// Network: ForceNetwork or ForceSubnetwork.
template <class Network>
[[nodiscard]] Clustering clustering(const Network& network);

}  // namespace thicket::graphs
