#include "thicket/graphs/percolation.hpp"

#include <algorithm>
#include <deque>
#include <optional>

namespace thicket::graphs {
namespace {

// w and -w are the same cycle walked both ways: keep the one whose first nonzero entry is positive.
ImageVector normalized(ImageVector w) {
  const auto first = std::find_if(w.begin(), w.end(), [](std::int64_t c) { return c != 0; });
  if (first != w.end() && *first < 0)
    for (std::int64_t& c : w) c = -c;
  return w;
}

}  // namespace

template <class Network>
std::vector<ClusterWrapping> wrapping_clusters(const Network& network) {
  const std::size_t n = boost::num_vertices(network);
  std::vector<std::optional<ImageVector>> image_of(n);
  std::vector<ClusterWrapping> wrapping;
  std::size_t component = 0;
  for (std::size_t root = 0; root < n; ++root) {
    if (image_of[root]) continue;
    ClusterWrapping cluster{.component = component++};
    image_of[root] = ImageVector{0, 0, 0};
    std::deque<std::size_t> frontier{root};
    while (!frontier.empty()) {
      const std::size_t u = frontier.front();
      frontier.pop_front();
      ++cluster.grains;
      for (const auto& edge : boost::make_iterator_range(boost::out_edges(u, network))) {
        const Contact& contact = network[edge];
        const std::size_t v = boost::target(edge, network);
        // image points from from_grain to the other grain; a self-contact is walked forward.
        const std::int64_t sign = contact.from_grain == u ? 1 : -1;
        ImageVector implied = *image_of[u];
        for (std::size_t k = 0; k < 3; ++k) implied[k] += sign * contact.image[k];
        if (!image_of[v]) {
          image_of[v] = implied;
          frontier.push_back(v);
          continue;
        }
        ImageVector winding;
        for (std::size_t k = 0; k < 3; ++k) winding[k] = implied[k] - (*image_of[v])[k];
        if (winding == ImageVector{0, 0, 0}) continue;
        winding = normalized(winding);
        if (std::find(cluster.windings.begin(), cluster.windings.end(), winding) == cluster.windings.end())
          cluster.windings.push_back(winding);
      }
    }
    for (const ImageVector& w : cluster.windings)
      for (std::size_t k = 0; k < 3; ++k) cluster.wraps[k] = cluster.wraps[k] || w[k] != 0;
    if (!cluster.windings.empty()) wrapping.push_back(std::move(cluster));
  }
  return wrapping;
}

template <class Network>
std::array<bool, 3> percolating_axes(const Network& network) {
  std::array<bool, 3> axes{false, false, false};
  for (const ClusterWrapping& cluster : wrapping_clusters(network))
    for (std::size_t k = 0; k < 3; ++k) axes[k] = axes[k] || cluster.wraps[k];
  return axes;
}

template std::vector<ClusterWrapping> wrapping_clusters(const ForceNetwork&);
template std::vector<ClusterWrapping> wrapping_clusters(const ForceSubnetwork&);
template std::array<bool, 3> percolating_axes(const ForceNetwork&);
template std::array<bool, 3> percolating_axes(const ForceSubnetwork&);

}  // namespace thicket::graphs
