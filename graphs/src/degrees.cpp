#include "thicket/graphs/degrees.hpp"

namespace thicket::graphs {

template <class Network>
std::vector<std::size_t> degree_histogram(const Network& network) {
  std::vector<std::size_t> grains_with_degree;
  for (const auto v : boost::make_iterator_range(boost::vertices(network))) {
    const auto degree = static_cast<std::size_t>(boost::out_degree(v, network));
    if (degree >= grains_with_degree.size()) grains_with_degree.resize(degree + 1, 0);
    ++grains_with_degree[degree];
  }
  return grains_with_degree;
}

template std::vector<std::size_t> degree_histogram(const ForceNetwork&);
template std::vector<std::size_t> degree_histogram(const ForceSubnetwork&);

}  // namespace thicket::graphs
