#include "thicket/graphs/force_network.hpp"

namespace thicket::graphs {

ForceNetwork build_force_network(const SnapshotView& snapshot) {
  const std::size_t n = snapshot.particle_count();
  ForceNetwork network(n);
  const std::span<const std::uint64_t> ids = snapshot.ids();
  const std::span<const double> radii = snapshot.radii();
  const std::span<const std::uint8_t> species = snapshot.species();
  // The grains' positions are optional: a network of contacts alone has its branch vectors.
  const bool with_positions = snapshot.has(Need::positions);
  const std::span<const Vec3> positions = with_positions ? snapshot.positions() : std::span<const Vec3>{};
  for (std::size_t k = 0; k < n; ++k) {
    Grain& grain = network[k];
    grain.id = ids[k];
    grain.radius = radii[k];
    grain.species = species[k];
    if (with_positions) grain.position = positions[k];
  }
  const std::span<const ContactRecord> contacts = snapshot.contacts();
  double total = 0.0;
  for (const ContactRecord& c : contacts) total += c.normal_total();
  const double mean = contacts.empty() ? 0.0 : total / static_cast<double>(contacts.size());
  for (const ContactRecord& c : contacts) {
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
