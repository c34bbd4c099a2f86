#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "thicket/physics/particle_system.hpp"

namespace thicket::physics {

// One pair's normal lubrication resistance, linear in the velocities: the force on i is
//   F_i = -c (n . (v_i - v_j) + s) n,  F_j = -F_i,
// where n . (v_i - v_j) + s = v_ij . n, s being n . (the Lees-Edwards velocity that
// PairFrame::relative_velocity adds for j's image).
struct SqueezedPair {
  std::uint32_t i = 0;
  std::uint32_t j = 0;
  Vec3 normal = Vec3::Zero();
  double resistance = 0.0;  // c: S (+ X in the `full` model) at h_eff
  double image_approach = 0.0;  // s
};

// How the last solve went.
struct SqueezeSolve {
  std::int64_t iterations = 0;
  double residual = 0.0;  // |A dw - rhs| / |rhs| (0 when there was nothing to solve)
  bool converged = true;
};

// The squeeze taken implicitly in the velocities (docs/physics.md, "Implicit squeeze"). With
// the other forces F of the step (evaluated at the half-step velocities v), the squeeze is the
// one at the next half-step velocities w = v + dt M^-1 (F + F_sq(w)), i.e. backward Euler over
// one step for the squeeze: with R the resistance matrix of the pairs (F_sq(w) = -R w + b,
// b from the Lees-Edwards image velocities),
//   (M + dt R) (w - v) = dt (F + F_sq(v)),
// which is symmetric positive definite (M > 0, R = sum_pairs c (e_i - e_j)(e_i - e_j)^T (x) nn^T
// positive semi-definite). Solved by conjugate gradients (Eigen's ConjugateGradient, matrix-free:
// the product is one pass over the pairs) with the 3x3 diagonal blocks M_k + dt sum c nn^T as
// preconditioner, to |residual| <= tolerance |dt (F + F_sq(v))|, starting from w - v = `guess`
// (e.g. the last step's change: the velocities change little from one step to the next), or
// from w = v when `guess` is empty. Writes w into `solution` (resized to the particles).
SqueezeSolve solve_squeeze(std::span<const SqueezedPair> pairs, std::span<const double> mass,
                           std::span<const Vec3> velocity, std::span<const Vec3> force, double dt, double tolerance,
                           std::int64_t max_iterations, std::vector<Vec3>& solution,
                           std::span<const Vec3> guess = {});

// The squeeze force on i of `pair` at the velocities `velocity`: -c (n . (v_i - v_j) + s) n.
[[nodiscard]] inline Vec3 squeeze_force_on_i(const SqueezedPair& pair, std::span<const Vec3> velocity) {
  const Vec3 relative = velocity[pair.i] - velocity[pair.j];
  return (-pair.resistance * (pair.normal.dot(relative) + pair.image_approach)) * pair.normal;
}

}  // namespace thicket::physics
