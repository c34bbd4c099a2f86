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
// at full size a last relaxation polishes towards `polish_tolerance` as far as it gets.
// A fast quench like this jams near phi_J ~ 0.64 for the 1:1.4 mixture (O'Hern, Silbert, Liu &
// Nagel, PRE 68, 011306 (2003)), so it is offered up to `reachable_volume_fraction`; a packing
// that jams earlier (overlaps that cannot be brought below 1%) is reported.
class CompressionPacker {
 public:
  static constexpr double reachable_volume_fraction = 0.64;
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
