#pragma once
#include <cstdint>
#include <span>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/physics/lees_edwards_box.hpp"

namespace thicket::physics {

struct RelaxationResult {
  double max_overlap_fraction = 0.0;  // largest delta / (smaller diameter of the pair)
  std::int64_t iterations = 0;
  bool converged = false;
};

// Removes overlaps by minimising the harmonic overlap energy U = sum_pairs delta^2 / 2 with FIRE
// (Bitzek, Koskinen, Gaehler, Moseler & Gumbsch, PRL 97, 170201 (2006)): damped dynamics of unit
// masses that mixes the velocity towards the force while the power F.v stays positive, and
// stops and shrinks the step when it turns negative. Below jamming the minimum has U = 0, which
// FIRE reaches in finitely many steps. Deterministic; positions stay wrapped in the box.
class OverlapRelaxation {
 public:
  struct Settings {
    double tolerance = 1e-3;            // stop when max delta / d_smaller <= this
    std::int64_t max_iterations = 50000;
    double initial_step = 0.05;         // in units of sqrt(m/k) = 1 (one harmonic period is 2 pi)
    double max_step = 0.5;
  };

  explicit OverlapRelaxation(Settings settings) : settings_(settings) {}

  // Relaxes `positions` (sphere radii `radii`) in a plain periodic box (no shear offset).
  RelaxationResult relax(std::span<Vec3> positions, std::span<const double> radii, const LeesEdwardsBox& box) const;

 private:
  Settings settings_;
};

}  // namespace thicket::physics
