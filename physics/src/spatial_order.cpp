#include "thicket/physics/spatial_order.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace thicket::physics {

std::vector<std::size_t> spatial_order(std::span<const Vec3> positions, const Vec3& box_size, double cell) {
  if (!(cell > 0.0)) throw std::invalid_argument("spatial_order: the cell width must be positive");
  const auto cells_along = [&](double length) { return std::max<long>(1, static_cast<long>(length / cell)); };
  const std::array<long, 3> counts{cells_along(box_size.x()), cells_along(box_size.y()), cells_along(box_size.z())};
  const auto cell_of = [&](double x, int axis) {
    const double fraction = x / box_size[axis];
    const long c = static_cast<long>(std::floor((fraction - std::floor(fraction)) * static_cast<double>(counts[axis])));
    return std::clamp(c, 0L, counts[static_cast<std::size_t>(axis)] - 1);
  };
  std::vector<long> key(positions.size());
  for (std::size_t k = 0; k < positions.size(); ++k) {
    const Vec3& x = positions[k];
    key[k] = (cell_of(x.y(), 1) * counts[0] + cell_of(x.x(), 0)) * counts[2] + cell_of(x.z(), 2);
  }
  std::vector<std::size_t> order(positions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

}  // namespace thicket::physics
