#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/physics/lees_edwards_box.hpp"

namespace thicket::physics {

// The cells of a Lees-Edwards box that hold particles, for finding the particles near a point.
// Only the occupied cells have a member list, and the table that finds a cell's list is sized
// by the particles, not by the box (issue 15, finding 10: a dense grid of lists took 3.3 GB
// for two spheres in a 600^3 box): a plain array of 4 bytes per cell when the box has at most
// `dense_cells_per_particle` cells per expected particle (a suspension has about one cell per
// two particles, where the array is the fastest lookup), else a hash map of the occupied cells.
// Across the y boundary the image layer is shifted by Delta in x, so there the x cells
// searched are those under the shifted interval [x - s - range, x - s + range] with
// s = +-Delta, which need not line up with the point's own x cell (the "extra column").
// A dimension with fewer than 3 cells is searched whole (and, for y, x is then searched whole
// too, since the same cell can hold both unshifted and shifted images); every cell is visited
// at most once per query.
class CellGrid {
 public:
  static constexpr std::size_t dense_cells_per_particle = 8;

  // Cells at least `min_cell_width` wide where the box allows it; `expected_particles` (how
  // many will be inserted) chooses the lookup table, and any number may be inserted.
  CellGrid(const Vec3& box_size, double min_cell_width, std::size_t expected_particles = 0);

  void clear();
  void insert(std::uint32_t index, const Vec3& position);

  // The occupied cells holding every inserted particle j whose position (through the
  // Lees-Edwards images at the box's current offset) may lie within `range` of `point` in each
  // coordinate. `range` must not exceed the minimum cell width. Replaces the contents of
  // `cells`, which are indices for members(), valid until the next insert or clear.
  void cells_near(const Vec3& point, double range, const LeesEdwardsBox& box,
                  std::vector<std::uint32_t>& cells) const;
  // The particles of an occupied cell, in the order they were inserted.
  [[nodiscard]] std::span<const std::uint32_t> members(std::uint32_t cell) const { return members_[cell]; }

  [[nodiscard]] const std::array<std::int32_t, 3>& counts() const { return counts_; }
  [[nodiscard]] double min_cell_width() const { return min_cell_width_; }
  // The cells holding at least one particle: at most the number inserted.
  [[nodiscard]] std::size_t occupied_cells() const { return members_.size(); }
  // Whether the occupied cells are found through a hash map (a box with many cells per particle).
  [[nodiscard]] bool hashed() const { return dense_cell_.empty(); }

 private:
  // (cz counts_y + cy) counts_x + cx: unique per cell (the counts are capped so that it fits).
  using CellKey = std::uint64_t;
  static constexpr std::uint32_t no_cell = UINT32_MAX;

  [[nodiscard]] std::int32_t cell_coordinate(double x, int axis) const;
  [[nodiscard]] CellKey key_of(std::int32_t cx, std::int32_t cy, std::int32_t cz) const {
    return (static_cast<CellKey>(cz) * static_cast<CellKey>(counts_[1]) + static_cast<CellKey>(cy)) *
               static_cast<CellKey>(counts_[0]) +
           static_cast<CellKey>(cx);
  }
  // The index into members_ of the cell, or no_cell if it holds no particle. Inline: a list
  // build asks it for every cell of every particle's query.
  [[nodiscard]] std::uint32_t occupied_cell(CellKey key) const {
    return dense_cell_.empty() ? hashed_occupied_cell(key) : dense_cell_[key];
  }
  [[nodiscard]] std::uint32_t hashed_occupied_cell(CellKey key) const;

  Vec3 box_size_;
  std::array<std::int32_t, 3> counts_{1, 1, 1};
  Vec3 width_;
  double min_cell_width_;
  std::vector<std::uint32_t> dense_cell_;                    // per cell key, when not hashed
  std::unordered_map<CellKey, std::uint32_t> hashed_cell_;  // occupied cells only, when hashed
  std::vector<std::vector<std::uint32_t>> members_;
};

}  // namespace thicket::physics
