#pragma once
#include "thicket/framework/sink.hpp"
#include "thicket/framework/state_reader.hpp"
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/physics/lees_edwards_box.hpp"

namespace thicket::physics {

// A candidate pair, i < j (indices into the particle arrays), and the periodic image of j it
// was listed through: r_ij = PairFrame::separation(x_i, x_j, image).
struct NeighbourPair {
  std::uint32_t i = 0;
  std::uint32_t j = 0;
  std::array<std::int8_t, 3> image{0, 0, 0};
};

// How a listed pair's image becomes a displacement at the current time. Between two builds the
// positions move continuously (they are wrapped into the box only at a build), so the image of
// j a pair was listed through stays the right one until the next build, and nothing is
// rounded or wrapped per pair and step. The image one layer above (image[1] = +1) is shifted
// by `layer_shift` in x: Delta at the build plus the shift travelled since, not reduced mod Lx,
// so that it moves continuously with the positions.
struct PairFrame {
  Vec3 size = Vec3::Ones();
  double layer_shift = 0.0;
  double layer_velocity = 0.0;  // gdot Ly: the image above moves by this in x

  // For positions wrapped into the box at its current offset (no build in between).
  [[nodiscard]] static PairFrame wrapped(const LeesEdwardsBox& box) {
    return {box.size(), box.offset(), box.image_velocity().x()};
  }
  // r_ij = x_j - x_i + (n_x L_x + n_y layer_shift, n_y L_y, n_z L_z), n = image. Written out
  // per component: the pair loops call it for every listed pair, and Eigen's 2-wide packets
  // cost shuffles on 3-vectors.
  [[nodiscard]] Vec3 separation(const Vec3& x_i, const Vec3& x_j, const std::array<std::int8_t, 3>& image) const {
    return {x_j.x() - x_i.x() + (image[0] * size.x() + image[1] * layer_shift),
            x_j.y() - x_i.y() + image[1] * size.y(), x_j.z() - x_i.z() + image[2] * size.z()};
  }
  // v_ij = v_i - v_j(image): the image above moves by layer_velocity in x.
  [[nodiscard]] Vec3 relative_velocity(const Vec3& v_i, const Vec3& v_j,
                                       const std::array<std::int8_t, 3>& image) const {
    return {v_i.x() - v_j.x() - image[1] * layer_velocity, v_i.y() - v_j.y(), v_i.z() - v_j.z()};
  }
};

// A Verlet list with a skin over a Lees-Edwards box (Allen & Tildesley, "Computer Simulation
// of Liquids", ch. 5), built in O(N) from a CellGrid from positions wrapped into the box. It
// holds every pair whose minimum-image centre distance is below a_i + a_j + reach + skin, with
// the image, so between rebuilds every pair within a_i + a_j + reach is listed as long as no
// pair separation has changed by more than the skin.
//
// Rebuild rule. Write v_i = gdot y_i x_hat + c_i (c_i: velocity relative to the imposed flow at
// the particle's current, unwrapped position). With positions moved as x += v dt, a listed
// separation r = x_j - x_i + shift changes in one step by
//   dt (c_j - c_i) + gdot dt (y_j - y_i + image_y Ly) x_hat = dt (c_j - c_i) + gdot dt r_y x_hat
// (the image above moves by gdot Ly, which is exactly the layer term). Summing the steps,
// |r(t) - r(build)| <= |C_i| + |C_j| + gdot t_b max|r_y|, with C_i = sum dt c_i and t_b the
// time since the build; while the change is below the skin, |r_y| < the list cutoff. So the
// list is rebuilt when 2 max_i |C_i| + gdot t_b cutoff reaches the skin. Only the motion
// relative to the flow counts: affine transport at the top of a tall box costs no rebuilds.
class NeighbourList {
 public:
  // `reach`: the largest surface gap at which a pair term acts (0 for contacts only);
  // `threads`: OpenMP threads of the per-step displacement update.
  NeighbourList(double reach, double skin, int threads = 1);

  // Lists the pairs anew from positions inside the box. Throws std::invalid_argument if the
  // box is too small for the minimum-image convention at this cutoff
  // (2 (2 a_max + reach + skin) > min L).
  void build(std::span<const Vec3> positions, std::span<const double> radii, const LeesEdwardsBox& box);
  // Adds one step's displacement relative to the flow, dt (v_k - gdot y_k x_hat), to the
  // running totals since the last build; `positions` are those before the step's drift.
  void add_displacements(std::span<const Vec3> positions, std::span<const Vec3> velocities, double shear_rate,
                         double dt);
  // add_displacements one particle at a time, for a pass over the particles that does more
  // (DemModule's kick-drift pass): displace() adds the step to one particle's total and returns
  // its |d|^2; record_largest() then takes the largest of them into the rebuild rule.
  static double displace(Vec3& displacement, const Vec3& position, const Vec3& velocity, double shear_rate,
                         double dt) {
    // In locals, and |d|^2 from them: reading the vector back right after its components were
    // stored (squaredNorm's 16-byte load of x and y) stalls on the store forwarding, 40% of the
    // kick-drift pass at 1e5 spheres (docs/benchmarks.md). The same sum, (x^2 + y^2) + z^2.
    const double x = displacement.x() + (velocity.x() - shear_rate * position.y()) * dt;
    const double y = displacement.y() + velocity.y() * dt;
    const double z = displacement.z() + velocity.z() * dt;
    displacement = Vec3(x, y, z);
    return x * x + y * y + z * z;
  }
  [[nodiscard]] Vec3* displacements() { return displacement_.data(); }
  [[nodiscard]] double largest_displacement() const { return max_displacement_; }
  void record_largest(double largest_squared);
  // The box and the positions were scaled by `factor` about the origin (LeesEdwardsBox::scale):
  // the listed images scale with them, and a compression brings unlisted pairs closer, by at
  // most (1 - S) of the cutoff for S the compression since the build, which the rebuild rule
  // adds to the motion.
  void scale(double factor);
  [[nodiscard]] bool needs_rebuild(const LeesEdwardsBox& box) const;
  // The frame the listed images refer to, at the box's current shift.
  [[nodiscard]] PairFrame frame(const LeesEdwardsBox& box) const;

  [[nodiscard]] std::span<const NeighbourPair> pairs() const { return pairs_; }
  [[nodiscard]] double reach() const { return reach_; }
  [[nodiscard]] double skin() const { return skin_; }
  [[nodiscard]] std::int64_t builds() const { return builds_; }

  // Checkpoints: the listed pairs in their order and the motion since the build, so that a
  // resumed run rebuilds when and as the uninterrupted one does.
  void write_checkpoint(Sink& state) const;
  void read_checkpoint(const StateReader& state);

 private:
  double reach_;
  double skin_;
  int threads_;
  double cutoff_ = 0.0;  // 2 a_max + reach + skin at the last build
  std::vector<NeighbourPair> pairs_;
  std::vector<Vec3> displacement_;
  double max_displacement_ = 0.0;
  double offset_at_build_ = 0.0;
  double shift_at_build_ = 0.0;
  double scale_since_build_ = 1.0;
  bool built_ = false;
  std::int64_t builds_ = 0;
};

}  // namespace thicket::physics
