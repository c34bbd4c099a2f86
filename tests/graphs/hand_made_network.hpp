#pragma once
// Small hand-made force networks for the graph tests.
#include <cstdint>
#include <utility>
#include <vector>

#include "thicket/graphs/force_network.hpp"

namespace thicket::graphs::testing {

// `grains` unit-radius grains and one contact per (i, j) pair, built through a snapshot as the
// observers build them.
inline ForceNetwork network_of(std::size_t grains, const std::vector<ContactRecord>& contacts) {
  std::vector<std::uint64_t> ids(grains);
  for (std::size_t k = 0; k < grains; ++k) ids[k] = 100 + k;
  const std::vector<double> radii(grains, 1.0);
  const std::vector<std::uint8_t> species(grains, 0);
  SnapshotView view;
  view.set_particles(ids, radii, species);
  view.set_contacts(contacts);
  return build_force_network(view);
}

// Unit normal forces, no images.
inline ForceNetwork network_of_pairs(std::size_t grains, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
  std::vector<ContactRecord> contacts;
  for (const auto& [i, j] : pairs) contacts.push_back({.i = i, .j = j, .normal_contact = 1.0});
  return network_of(grains, contacts);
}

}  // namespace thicket::graphs::testing
