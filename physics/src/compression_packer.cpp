#include "thicket/physics/compression_packer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/overlap_relaxation.hpp"
#include "thicket/physics/spatial_order.hpp"

namespace thicket::physics {

CompressedPacking CompressionPacker::pack(std::span<const double> given_diameters, const Vec3& box_size) const {
  double solid = 0.0;
  for (const double d : given_diameters) solid += std::numbers::pi / 6.0 * d * d * d;
  const double target = solid / box_size.prod();
  const double start = std::min(target, start_volume_fraction);
  // Diameters scale as the cube root of the volume fraction.
  double scale = std::cbrt(start / target);
  std::vector<double> scaled(given_diameters.begin(), given_diameters.end());
  for (double& d : scaled) d *= scale;
  const std::vector<Vec3> inserted = RandomInsertionPacker(seed_).pack(scaled, box_size);
  // The relaxation works on the spheres in a spatial order (neighbours near in memory: at
  // 1e5-1e6 spheres random order makes every pair access a cache miss); the result goes back
  // in the given order at the end.
  const double largest = *std::max_element(given_diameters.begin(), given_diameters.end());
  const std::vector<std::size_t> order = spatial_order(inserted, box_size, largest);
  std::vector<double> diameters(order.size());
  CompressedPacking packing{std::vector<Vec3>(order.size()), 0.0};
  std::vector<Vec3>& centres = packing.centres;
  for (std::size_t k = 0; k < order.size(); ++k) {
    diameters[k] = given_diameters[order[k]];
    centres[k] = inserted[order[k]];
  }
  const auto in_given_order = [&order](CompressedPacking sorted) {
    CompressedPacking result{std::vector<Vec3>(order.size()), sorted.max_overlap_fraction};
    for (std::size_t k = 0; k < order.size(); ++k) result.centres[order[k]] = sorted.centres[k];
    return result;
  };

  const LeesEdwardsBox box(box_size, 0.0);
  OverlapRelaxation::Settings settings;
  settings.tolerance = tolerance;
  const OverlapRelaxation relaxation(settings);
  std::vector<double> radii(diameters.size());
  for (std::size_t k = 0; k < radii.size(); ++k) radii[k] = 0.5 * scale * diameters[k];
  // Growth in steps of 2% in volume fraction; a step whose relaxation does not converge is
  // taken back and retried at half the size, down to 0.1%, so that the last per cent before
  // the target (near and above jamming, where FIRE converges slowly) is approached gently.
  double volume_step = 1.02;
  std::vector<Vec3> relaxed = centres;
  while (scale < 1.0) {
    const double previous_scale = scale;
    scale = std::min(1.0, scale * std::cbrt(volume_step));
    for (std::size_t k = 0; k < radii.size(); ++k) radii[k] = 0.5 * scale * diameters[k];
    const RelaxationResult result = relaxation.relax(centres, radii, box);
    if (!result.converged) {
      if (volume_step > 1.0 + 2.0 * minimum_growth_step) {
        scale = previous_scale;
        centres = relaxed;
        volume_step = 1.0 + 0.5 * (volume_step - 1.0);
        continue;
      }
      std::ostringstream message;
      message << "the growing packing jammed at volume fraction " << target * scale * scale * scale
              << " (largest overlap " << result.max_overlap_fraction << " of a diameter after "
              << result.iterations << " relaxation steps)";
      throw PackingError(message.str());
    }
    relaxed = centres;
    packing.max_overlap_fraction = result.max_overlap_fraction;
  }
  // Below jamming the overlaps can go to zero; above it they stay. Take what a bounded polish
  // reaches, unless it made the worst overlap larger.
  if (packing.max_overlap_fraction <= polish_tolerance) return in_given_order(std::move(packing));
  OverlapRelaxation::Settings polish = settings;
  polish.tolerance = polish_tolerance;
  polish.max_iterations = 20000;
  std::vector<Vec3> polished = centres;
  const RelaxationResult result = OverlapRelaxation(polish).relax(polished, radii, box);
  if (result.max_overlap_fraction < packing.max_overlap_fraction) {
    centres = std::move(polished);
    packing.max_overlap_fraction = result.max_overlap_fraction;
  }
  return in_given_order(std::move(packing));
}

}  // namespace thicket::physics
