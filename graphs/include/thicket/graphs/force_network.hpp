#pragma once
#include <array>
#include <cstdint>

#include <boost/graph/adjacency_list.hpp>

#include "thicket/framework/snapshot.hpp"

namespace thicket::graphs {

// A vertex: one particle.
struct Grain {
  std::uint64_t id = 0;
  double radius = 0.0;
  std::uint8_t species = 0;
  Vec3 position = Vec3::Zero();
};

// An edge: one contact, with the forces and the periodic image of its branch vector. The
// branch, image and tangential force are seen from grain `from_grain` (the snapshot's i): an
// undirected edge does not remember its orientation, and the winding of a cycle needs it.
struct Contact {
  std::size_t from_grain = 0;           // vertex index of i; the other end is j
  double normal_force = 0.0;            // total normal force (contact + lubrication), repulsive > 0
  double normal_contact_force = 0.0;    // contact part only
  Vec3 tangential_force = Vec3::Zero();
  double theta = 0.0;                   // normal_force / <normal_force> over the snapshot
  ContactState state = ContactState::frictionless;
  Vec3 branch = Vec3::Zero();
  std::array<std::int32_t, 3> image{0, 0, 0};
};

using ForceNetwork = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, Grain, Contact>;

// The contact network of a snapshot (needs positions and contacts): one vertex per particle,
// in snapshot order, one edge per contact.
[[nodiscard]] ForceNetwork build_force_network(const SnapshotView& snapshot);

}  // namespace thicket::graphs
