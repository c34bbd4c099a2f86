#include "thicket/physics/random_insertion_packer.hpp"

#include <algorithm>
#include <numeric>
#include <random>
#include <string>

#include "thicket/physics/cell_grid.hpp"
#include "thicket/physics/lees_edwards_box.hpp"

namespace thicket::physics {
namespace {

// The top 53 bits as a double in [0, 1): the same numbers on every standard library, unlike
// std::uniform_real_distribution, whose algorithm is unspecified.
double unit_interval(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

}  // namespace

std::vector<Vec3> RandomInsertionPacker::pack(std::span<const double> diameters, const Vec3& box_size) const {
  const std::size_t n = diameters.size();
  std::vector<Vec3> centres(n, Vec3::Zero());
  if (n == 0) return centres;
  const double largest = *std::max_element(diameters.begin(), diameters.end());
  // A plain periodic box: the packing is made before any shear.
  const LeesEdwardsBox box(box_size, 0.0);
  if (2.0 * largest > box_size.minCoeff()) {
    throw PackingError("the box is smaller than two of the largest spheres");
  }
  CellGrid grid(box_size, largest, n);

  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return diameters[a] > diameters[b]; });

  std::mt19937_64 engine(seed_);
  std::vector<std::uint32_t> cells;
  std::size_t placed = 0;
  for (const std::size_t k : order) {
    bool found = false;
    for (std::int64_t attempt = 0; attempt < attempts_per_sphere_ && !found; ++attempt) {
      const Vec3 candidate(unit_interval(engine) * box_size.x(), unit_interval(engine) * box_size.y(),
                           unit_interval(engine) * box_size.z());
      // Any sphere it can touch has its centre within (d_k + d_max)/2 <= d_max.
      grid.cells_near(candidate, largest, box, cells);
      found = true;
      for (const std::uint32_t cell : cells) {
        for (const std::uint32_t other : grid.members(cell)) {
          const double contact = 0.5 * (diameters[k] + diameters[other]);
          if (box.minimum_image(candidate, centres[other]).branch.squaredNorm() < contact * contact) {
            found = false;
            break;
          }
        }
        if (!found) break;
      }
      if (found) centres[k] = candidate;
    }
    if (!found) {
      throw PackingError("random insertion found no place for sphere " + std::to_string(placed + 1) + " of " +
                         std::to_string(n) + " after " + std::to_string(attempts_per_sphere_) + " attempts");
    }
    grid.insert(static_cast<std::uint32_t>(k), centres[k]);
    ++placed;
  }
  return centres;
}

}  // namespace thicket::physics
