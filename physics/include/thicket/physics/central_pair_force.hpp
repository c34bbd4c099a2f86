#pragma once
// The base of a pair force along the line of centres that depends on the pair's gap and radii
// alone, e.g. a screened electrostatic repulsion or a van der Waals attraction: the loop over
// the neighbour pairs (Lees-Edwards images, threads), the stress and the reach come from here,
// and a term says only its force law (docs/writing-a-force.md).
#include <optional>
#include <string_view>

#include "thicket/physics/force_term.hpp"

namespace thicket::physics {

class CentralPairForce : public ForceTerm {
 public:
  // The largest gap h = |r| - a_i - a_j at which magnitude() may be nonzero, for every pair.
  explicit CentralPairForce(double reach);

  // The force law: the magnitude f of the force along the line of centres at gap h
  // (negative while the spheres overlap), positive when repulsive. Called once per pair
  // within reach at each step, on several threads at once: it must not change the term.
  [[nodiscard]] virtual double magnitude(double gap, double radius_i, double radius_j) const = 0;

  [[nodiscard]] std::optional<double> pair_reach() const final { return reach_; }
  // The force follows from the positions alone: nothing to carry from one step to the next.
  [[nodiscard]] bool resumable() const final { return true; }
  // F_i = -f n and F_j = +f n, n = r_ij/|r_ij| from i to j; no torque.
  void add_forces(const ForceContext& context, ParticleSystem& particles) final;
  // (1/V) sum_pairs sym(r_ij (x) F_i), the convention of the contact term, into the stress
  // part named after the term (StressParts::other_term).
  void add_stress(const ForceContext& context, const ParticleSystem& particles, StressParts& stress) const final;

 private:
  // F_i of one pair at its present positions (nullopt beyond the reach), with its branch
  // vector: the one computation add_forces and add_stress share.
  [[nodiscard]] std::optional<Vec3> force_on_i(const PairFrame& frame, const ParticleSystem& particles, const NeighbourPair& pair,
                                Vec3& branch) const;

  double reach_;
};

}  // namespace thicket::physics
