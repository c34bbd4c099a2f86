#include "thicket/graphs/force_network.hpp"

#include <algorithm>

#include <boost/graph/connected_components.hpp>

namespace thicket::graphs {

ForceNetwork build_force_network(const SnapshotView& snapshot) {
  const std::size_t n = snapshot.particle_count();
  ForceNetwork network(n);
  for (std::size_t k = 0; k < n; ++k) {
    Grain& grain = network[k];
    grain.id = snapshot.ids[k];
    grain.radius = snapshot.radii[k];
    grain.species = snapshot.species.empty() ? 0 : snapshot.species[k];
    if (!snapshot.positions.empty()) grain.position = snapshot.positions[k];
  }
  double total = 0.0;
  for (const ContactRecord& c : snapshot.contacts) total += c.normal_total();
  const double mean = snapshot.contacts.empty() ? 0.0 : total / static_cast<double>(snapshot.contacts.size());
  for (const ContactRecord& c : snapshot.contacts) {
    Contact edge;
    edge.normal_force = c.normal_total();
    edge.normal_contact_force = c.normal_contact;
    edge.tangential_force = c.tangential;
    edge.theta = mean > 0.0 ? edge.normal_force / mean : 0.0;
    edge.state = c.state;
    edge.branch = c.branch;
    edge.image = c.image;
    boost::add_edge(c.i, c.j, edge, network);
  }
  return network;
}

std::vector<std::size_t> cluster_sizes(const ForceNetwork& network) {
  const std::size_t n = boost::num_vertices(network);
  std::vector<std::size_t> component(n);
  const std::size_t count = boost::connected_components(network, component.data());
  std::vector<std::size_t> sizes(count, 0);
  for (std::size_t v = 0; v < n; ++v) ++sizes[component[v]];
  std::erase_if(sizes, [](std::size_t s) { return s < 2; });
  std::sort(sizes.begin(), sizes.end(), std::greater<>());
  return sizes;
}

}  // namespace thicket::graphs
