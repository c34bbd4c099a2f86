#include "thicket/graphs/force_network.hpp"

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
    edge.from_grain = c.i;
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

}  // namespace thicket::graphs
