#include "thicket/physics/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <boost/container/small_vector.hpp>

namespace thicket::physics {
namespace {

// A query covers at most 3 (or 4, with the shifted column) cells per axis unless the axis is
// searched whole: in place, so the per-particle query of a list build allocates nothing.
using CellColumns = boost::container::small_vector<std::int32_t, 8>;

// 2^21 cells per axis keep a cell's key, (cz ny + cy) nx + cx, below 2^63. (Memory does not
// need a cap: the table is dense only for at most dense_cells_per_particle cells per particle.)
constexpr double max_cells_per_axis = 2097152.0;

std::int32_t positive_mod(std::int32_t a, std::int32_t n) {
  const std::int32_t r = a % n;
  return r < 0 ? r + n : r;
}

// The cell columns along one axis covering [lo, hi], or all of them when the axis is searched
// whole; each appears once.
void covered_cells(double lo, double hi, double width, std::int32_t count, bool whole,
                   CellColumns& out) {
  out.clear();
  if (whole) {
    for (std::int32_t c = 0; c < count; ++c) out.push_back(c);
    return;
  }
  const auto first = static_cast<std::int32_t>(std::floor(lo / width));
  const auto last = static_cast<std::int32_t>(std::floor(hi / width));
  for (std::int32_t c = first; c <= last && c - first < count; ++c) out.push_back(positive_mod(c, count));
}

}  // namespace

CellGrid::CellGrid(const Vec3& box_size, double min_cell_width, std::size_t expected_particles)
    : box_size_(box_size), width_(box_size), min_cell_width_(min_cell_width) {
  if (!(min_cell_width > 0.0)) throw std::invalid_argument("CellGrid: the cell width must be positive");
  double cells = 1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double fit = std::floor(box_size[axis] / min_cell_width);
    counts_[axis] = static_cast<std::int32_t>(std::clamp(fit, 1.0, max_cells_per_axis));
    width_[axis] = box_size[axis] / counts_[axis];
    cells *= counts_[axis];
  }
  if (cells <= static_cast<double>(dense_cells_per_particle) * static_cast<double>(expected_particles)) {
    dense_cell_.assign(static_cast<std::size_t>(cells), no_cell);
  } else {
    hashed_cell_.reserve(expected_particles);
  }
  members_.reserve(std::min<std::size_t>(expected_particles, static_cast<std::size_t>(cells)));
}

void CellGrid::clear() {
  std::fill(dense_cell_.begin(), dense_cell_.end(), no_cell);
  hashed_cell_.clear();
  members_.clear();
}

std::uint32_t CellGrid::hashed_occupied_cell(CellKey key) const {
  const auto found = hashed_cell_.find(key);
  return found == hashed_cell_.end() ? no_cell : found->second;
}

std::int32_t CellGrid::cell_coordinate(double x, int axis) const {
  const auto c = static_cast<std::int32_t>(std::floor(x / width_[axis]));
  return std::clamp(c, 0, counts_[axis] - 1);
}

void CellGrid::insert(std::uint32_t index, const Vec3& position) {
  const CellKey key = key_of(cell_coordinate(position.x(), 0), cell_coordinate(position.y(), 1),
                             cell_coordinate(position.z(), 2));
  std::uint32_t cell = occupied_cell(key);
  if (cell == no_cell) {
    cell = static_cast<std::uint32_t>(members_.size());
    members_.emplace_back();
    if (dense_cell_.empty()) {
      hashed_cell_.emplace(key, cell);
    } else {
      dense_cell_[key] = cell;
    }
  }
  members_[cell].push_back(index);
}

void CellGrid::cells_near(const Vec3& point, double range, const LeesEdwardsBox& box,
                          std::vector<std::uint32_t>& cells) const {
  cells.clear();
  const bool whole_y = counts_[1] < 3;
  const bool whole_z = counts_[2] < 3;
  const bool whole_x = counts_[0] < 3 || whole_y;
  for (int axis = 0; axis < 3; ++axis) {
    const bool whole = axis == 0 ? whole_x : axis == 1 ? whole_y : whole_z;
    if (!whole && range > width_[axis] * (1.0 + 1e-12)) {
      throw std::invalid_argument("CellGrid::cells_near: range exceeds the cell width");
    }
  }
  CellColumns zs;
  CellColumns xs;
  covered_cells(point.z() - range, point.z() + range, width_[2], counts_[2], whole_z, zs);

  const auto visit_layer = [&](std::int32_t cy, double shift) {
    covered_cells(point.x() - shift - range, point.x() - shift + range, width_[0], counts_[0], whole_x, xs);
    for (const std::int32_t cz : zs) {
      for (const std::int32_t cx : xs) {
        const std::uint32_t cell = occupied_cell(key_of(cx, cy, cz));
        if (cell != no_cell) cells.push_back(cell);
      }
    }
  };

  if (whole_y) {
    for (std::int32_t cy = 0; cy < counts_[1]; ++cy) visit_layer(cy, 0.0);
    return;
  }
  const auto first = static_cast<std::int32_t>(std::floor((point.y() - range) / width_[1]));
  const auto last = static_cast<std::int32_t>(std::floor((point.y() + range) / width_[1]));
  for (std::int32_t cy = first; cy <= last; ++cy) {
    // The layer above the box (cy >= count) is the bottom layer shifted by +Delta, the one
    // below is the top layer shifted by -Delta.
    const std::int32_t image = cy < 0 ? -1 : (cy >= counts_[1] ? 1 : 0);
    visit_layer(cy - image * counts_[1], image * box.offset());
  }
}

}  // namespace thicket::physics
