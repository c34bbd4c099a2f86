#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/physics/lees_edwards_box.hpp"

namespace thicket::physics {

// A candidate pair, i < j (indices into the particle arrays).
struct NeighbourPair {
  std::uint32_t i = 0;
  std::uint32_t j = 0;
};

// A Verlet list with a skin over a Lees-Edwards box (Allen & Tildesley, "Computer Simulation
// of Liquids", ch. 5), built in O(N) from a CellGrid. It holds every pair whose minimum-image
// centre distance is below a_i + a_j + reach + skin, so between rebuilds every pair within
// a_i + a_j + reach is listed as long as no pair separation has changed by more than the skin.
//
// Rebuild rule: with D_i = sum over steps of v_i dt (lab-frame velocities, accumulated across
// boundary crossings), a listed separation changes by at most |D_i| + |D_j| + |dDelta|, dDelta
// being how far the images moved since the build. (Unfolding the Lees-Edwards lattice, a
// particle in image layer n has lab velocity V - n gdot Ly x_hat, and for a pair closer than
// Ly/2 the layer indices differ by at most one, hence one |dDelta|.) So the list is rebuilt
// when 2 max_i |D_i| + |dDelta| reaches the skin. The displacements include the affine motion:
// conservative, and simple to prove.
class NeighbourList {
 public:
  // `reach`: the largest surface gap at which a pair term acts (0 for contacts only).
  NeighbourList(double reach, double skin);

  // Lists the pairs anew. Throws std::invalid_argument if the box is too small for the
  // minimum-image convention at this cutoff (2 (2 a_max + reach + skin) > min L).
  void build(std::span<const Vec3> positions, std::span<const double> radii, const LeesEdwardsBox& box);
  // Adds one step's displacements (velocity * dt) to the running totals since the last build.
  void add_displacements(std::span<const Vec3> velocities, double dt);
  [[nodiscard]] bool needs_rebuild(const LeesEdwardsBox& box) const;

  [[nodiscard]] std::span<const NeighbourPair> pairs() const { return pairs_; }
  [[nodiscard]] double reach() const { return reach_; }
  [[nodiscard]] double skin() const { return skin_; }
  [[nodiscard]] std::int64_t builds() const { return builds_; }

 private:
  double reach_;
  double skin_;
  std::vector<NeighbourPair> pairs_;
  std::vector<Vec3> displacement_;
  double max_displacement_ = 0.0;
  double shift_at_build_ = 0.0;
  bool built_ = false;
  std::int64_t builds_ = 0;
};

}  // namespace thicket::physics
