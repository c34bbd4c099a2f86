#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"

namespace thicket::physics {

// An order of the particles for cache locality: by slab of thickness `cell` along y (the
// gradient direction), then along x, then z, each in cells of that width; ties keep their
// order. Neighbours then sit a few slabs apart in memory, and shear keeps it so: it moves
// whole slabs past each other in x but does not move particles between slabs, so the order
// degrades only as fast as particles diffuse across the gradient. Returns the permutation:
// element k of the ordered sequence is element order[k] of the input.
[[nodiscard]] std::vector<std::size_t> spatial_order(std::span<const Vec3> positions, const Vec3& box_size,
                                                     double cell);

}  // namespace thicket::physics
