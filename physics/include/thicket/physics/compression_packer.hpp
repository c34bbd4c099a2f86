#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/physics/random_insertion_packer.hpp"

namespace thicket::physics {

struct CompressedPacking {
  std::vector<Vec3> centres;
  double max_overlap_fraction = 0.0;  // largest delta / (smaller diameter of the pair)
};

// Dense amorphous packings by growth: random sequential insertion of the spheres shrunk to
// phi = 0.3, then the diameters grow in steps of 2% in volume fraction, each step followed by an
// OverlapRelaxation (FIRE) until no overlap exceeds `tolerance` (1%) of the smaller diameter;
// a step that does not relax is retried at half the size, down to `minimum_growth_step`.
// At full size a last relaxation polishes towards `polish_tolerance` as far as it gets.
// A quench like this jams near phi_J ~ 0.64-0.65 for the 1:1.4 mixture (O'Hern, Silbert, Liu &
// Nagel, PRE 68, 011306 (2003)); overlaps of up to 1% let it go a little beyond, which the
// paper's frictionless sweeps need (their phi_J is ~0.65). It is offered up to
// `reachable_volume_fraction`; a packing that jams earlier (overlaps that cannot be brought
// below 1%) is reported.
class CompressionPacker {
 public:
  static constexpr double reachable_volume_fraction = 0.65;
  static constexpr double minimum_growth_step = 1e-3;  // in volume fraction, relative
  static constexpr double start_volume_fraction = 0.3;
  static constexpr double tolerance = 1e-2;
  static constexpr double polish_tolerance = 1e-4;

  explicit CompressionPacker(std::uint64_t seed) : seed_(seed) {}

  // Centres for spheres of these diameters (in order) in [0, L)^3, overlaps <= tolerance d;
  // throws PackingError when a growth step cannot be relaxed (jammed).
  [[nodiscard]] CompressedPacking pack(std::span<const double> diameters, const Vec3& box_size) const;

 private:
  std::uint64_t seed_;
};

}  // namespace thicket::physics
