#include "thicket/physics/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "thicket/framework/vector_datasets.hpp"
#include "thicket/physics/cell_grid.hpp"
#include "thicket/physics/pair_force_buffers.hpp"  // min_particles_per_parallel_loop

namespace thicket::physics {

NeighbourList::NeighbourList(double reach, double skin, int threads) : reach_(reach), skin_(skin), threads_(threads) {
  if (!(reach >= 0.0) || !(skin > 0.0)) {
    throw std::invalid_argument("NeighbourList: reach must be >= 0 and skin > 0");
  }
}

void NeighbourList::build(std::span<const Vec3> positions, std::span<const double> radii,
                          const LeesEdwardsBox& box) {
  const std::size_t n = positions.size();
  const double max_radius = radii.empty() ? 0.0 : *std::max_element(radii.begin(), radii.end());
  const double cutoff = 2.0 * max_radius + reach_ + skin_;
  if (2.0 * cutoff > box.size().minCoeff()) {
    throw std::invalid_argument("the box (smallest side " + std::to_string(box.size().minCoeff()) +
                                ") must be at least twice the neighbour cutoff " + std::to_string(cutoff) +
                                " (largest diameter + reach + skin) for the minimum-image convention");
  }
  CellGrid grid(box.size(), cutoff, n);
  for (std::size_t k = 0; k < n; ++k) grid.insert(static_cast<std::uint32_t>(k), positions[k]);

  pairs_.clear();
  std::vector<std::uint32_t> cells;
  for (std::size_t a = 0; a < n; ++a) {
    const auto i = static_cast<std::uint32_t>(a);
    grid.cells_near(positions[a], cutoff, box, cells);
    const std::size_t first_new = pairs_.size();
    for (const std::uint32_t cell : cells) {
      for (const std::uint32_t j : grid.members(cell)) {
        if (j <= i) continue;
        const double listed = radii[i] + radii[j] + reach_ + skin_;
        const MinimumImage separation = box.minimum_image(positions[i], positions[j]);
        if (separation.branch.squaredNorm() < listed * listed) {
          // |image| <= 1 in each direction: the box is at least twice the cutoff.
          pairs_.push_back({i, j,
                            {static_cast<std::int8_t>(separation.image[0]), static_cast<std::int8_t>(separation.image[1]),
                             static_cast<std::int8_t>(separation.image[2])}});
        }
      }
    }
    // Sorted by j within each i, so the summation order depends only on the positions at the
    // build, not on the cell layout.
    std::sort(pairs_.begin() + static_cast<std::ptrdiff_t>(first_new), pairs_.end(),
              [](const NeighbourPair& p, const NeighbourPair& q) { return p.j < q.j; });
  }
  displacement_.assign(n, Vec3::Zero());
  max_displacement_ = 0.0;
  cutoff_ = cutoff;
  offset_at_build_ = box.offset();
  shift_at_build_ = box.travelled_shift();
  scale_since_build_ = 1.0;
  built_ = true;
  ++builds_;
}

void NeighbourList::add_displacements(std::span<const Vec3> positions, std::span<const Vec3> velocities,
                                      double shear_rate, double dt) {
  double max_sq = max_displacement_ * max_displacement_;
  const std::size_t n = velocities.size();
  Vec3* displacement = displacement_.data();
  // The maximum does not depend on the order: any split over threads gives the same.
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(max : max_sq) \
    if (n >= min_particles_per_parallel_loop)
  for (std::size_t k = 0; k < n; ++k) {
    max_sq = std::max(max_sq, displace(displacement[k], positions[k], velocities[k], shear_rate, dt));
  }
  max_displacement_ = std::sqrt(max_sq);
}

void NeighbourList::record_largest(double largest_squared) {
  max_displacement_ = std::sqrt(std::max(max_displacement_ * max_displacement_, largest_squared));
}

void NeighbourList::scale(double factor) {
  offset_at_build_ *= factor;
  shift_at_build_ *= factor;
  scale_since_build_ *= factor;
}

bool NeighbourList::needs_rebuild(const LeesEdwardsBox& box) const {
  if (!built_) return true;
  // gdot t_b = (shift travelled since the build) / Ly.
  const double affine = std::abs(box.travelled_shift() - shift_at_build_) / box.size().y() * cutoff_ +
                        std::abs(1.0 - scale_since_build_) * cutoff_;
  // A non-finite displacement (a blown-up particle) asks for none: the grid could not place
  // it, and the guard names the particle after the step.
  return 2.0 * max_displacement_ + affine >= skin_;
}

PairFrame NeighbourList::frame(const LeesEdwardsBox& box) const {
  return {box.size(), offset_at_build_ + (box.travelled_shift() - shift_at_build_), box.image_velocity().x()};
}


void NeighbourList::write_checkpoint(Sink& state) const {
  std::vector<std::int64_t> pairs;
  pairs.reserve(5 * pairs_.size());
  for (const NeighbourPair& pair : pairs_) {
    pairs.insert(pairs.end(), {pair.i, pair.j, pair.image[0], pair.image[1], pair.image[2]});
  }
  state.write("pairs", std::span<const std::int64_t>(pairs), {pairs_.size(), 5});
  write_vectors(state, "displacement", displacement_);
  const std::vector<double> reals{cutoff_, max_displacement_, offset_at_build_, shift_at_build_, scale_since_build_};
  state.write("reals", std::span<const double>(reals), {reals.size()});
  write_value(state, "built", std::int64_t{built_ ? 1 : 0});
  write_value(state, "builds", builds_);
}

void NeighbourList::read_checkpoint(const StateReader& state) {
  const std::vector<std::int64_t> pairs = state.integers("pairs");
  const std::vector<double> reals = state.reals("reals");
  if (pairs.size() % 5 != 0 || reals.size() != 5) throw std::runtime_error(state.path() + ": not a neighbour list's checkpoint");
  pairs_.clear();
  pairs_.reserve(pairs.size() / 5);
  for (std::size_t r = 0; r < pairs.size(); r += 5) {
    pairs_.push_back({static_cast<std::uint32_t>(pairs[r]), static_cast<std::uint32_t>(pairs[r + 1]),
                      {static_cast<std::int8_t>(pairs[r + 2]), static_cast<std::int8_t>(pairs[r + 3]),
                       static_cast<std::int8_t>(pairs[r + 4])}});
  }
  displacement_ = state.vectors("displacement");
  cutoff_ = reals[0];
  max_displacement_ = reals[1];
  offset_at_build_ = reals[2];
  shift_at_build_ = reals[3];
  scale_since_build_ = reals[4];
  built_ = state.integer("built") != 0;
  builds_ = state.integer("builds");
}

}  // namespace thicket::physics
