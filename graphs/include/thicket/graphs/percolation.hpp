#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "thicket/graphs/subnetworks.hpp"

namespace thicket::graphs {

// A vector of periodic lattice images (Lees-Edwards: the y image also shifts x by Delta, but a
// winding is counted in images, so integers suffice).
using ImageVector = std::array<std::int64_t, 3>;

// How one cluster (component of two or more grains, or a grain touching its own image) wraps.
struct ClusterWrapping {
  std::size_t component = 0;  // components numbered in the order of their lowest grain index
  std::size_t grains = 0;
  std::vector<ImageVector> windings;  // distinct nonzero cycle windings, sign-normalized
  std::array<bool, 3> wraps{false, false, false};  // x, y, z: some winding is nonzero there
};

// Windings from the image offsets along cycles: a search from each cluster's root gives every
// grain its image relative to the root, adding an edge's image when walked from its from_grain
// and subtracting it when walked the other way; an edge whose implied image differs from the
// assigned one closes a cycle that winds by the difference. Only wrapping clusters are listed.
template <class Network>
[[nodiscard]] std::vector<ClusterWrapping> wrapping_clusters(const Network& network);

// Per axis: does some cluster wrap the periodic box along it?
template <class Network>
[[nodiscard]] std::array<bool, 3> percolating_axes(const Network& network);

}  // namespace thicket::graphs
