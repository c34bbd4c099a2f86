#pragma once
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"

namespace thicket::physics {

class PackingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Random sequential insertion (Widom 1966; Feder 1980): spheres are placed one by one,
// largest first, at uniformly random points of the periodic box, a point being rejected if
// the sphere would overlap one already placed. Amorphous and without lattice memory, but it
// jams near phi = 0.38 for equal spheres, so it is offered up to `reachable_volume_fraction`.
// Deterministic for a seed: std::mt19937_64 and a fixed mapping of its output to [0, 1).
class RandomInsertionPacker {
 public:
  static constexpr double reachable_volume_fraction = 0.35;

  explicit RandomInsertionPacker(std::uint64_t seed, std::int64_t attempts_per_sphere = 2'000'000)
      : seed_(seed), attempts_per_sphere_(attempts_per_sphere) {}

  // Centres for spheres of these diameters (in the same order) in [0, L)^3; throws
  // PackingError when a sphere finds no place within the attempt budget.
  [[nodiscard]] std::vector<Vec3> pack(std::span<const double> diameters, const Vec3& box_size) const;

 private:
  std::uint64_t seed_;
  std::int64_t attempts_per_sphere_;
};

}  // namespace thicket::physics
