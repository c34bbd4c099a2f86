#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/physics/lees_edwards_box.hpp"

namespace thicket::physics {

// A grid of cells over a Lees-Edwards box for finding the particles near a point.
// Across the y boundary the image layer is shifted by Delta in x, so there the x cells
// searched are those under the shifted interval [x - s - range, x - s + range] with
// s = +-Delta, which need not line up with the point's own x cell (the "extra column").
// A dimension with fewer than 3 cells is searched whole (and, for y, x is then searched whole
// too, since the same cell can hold both unshifted and shifted images); every cell is visited
// at most once per query.
class CellGrid {
 public:
  // Cells at least `min_cell_width` wide where the box allows it.
  CellGrid(const Vec3& box_size, double min_cell_width);

  void clear();
  void insert(std::uint32_t index, const Vec3& position);

  // The cells holding every inserted particle j whose position (through the Lees-Edwards
  // images at the box's current offset) may lie within `range` of `point` in each coordinate.
  // `range` must not exceed the minimum cell width. Replaces the contents of `cells`.
  void cells_near(const Vec3& point, double range, const LeesEdwardsBox& box,
                  std::vector<std::uint32_t>& cells) const;
  [[nodiscard]] std::span<const std::uint32_t> members(std::uint32_t cell) const { return cells_[cell]; }

  [[nodiscard]] const std::array<std::int32_t, 3>& counts() const { return counts_; }
  [[nodiscard]] double min_cell_width() const { return min_cell_width_; }

 private:
  [[nodiscard]] std::int32_t cell_coordinate(double x, int axis) const;
  [[nodiscard]] std::uint32_t flat_index(std::int32_t cx, std::int32_t cy, std::int32_t cz) const;

  Vec3 box_size_;
  std::array<std::int32_t, 3> counts_{1, 1, 1};
  Vec3 width_;
  double min_cell_width_;
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace thicket::physics
