#include "thicket/physics/compression_packer.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/species_mix.hpp"

namespace thicket::physics {
namespace {

TEST(CompressionPacker, GrowsADensePackingWithOverlapsBelowTheTolerance) {
  const std::vector<double> diameters{1.0, 1.4};
  const std::vector<std::size_t> counts = species_counts(300, diameters, {});
  std::vector<double> per_sphere;
  for (std::size_t k = 0; k < counts.size(); ++k) per_sphere.insert(per_sphere.end(), counts[k], diameters[k]);
  const Vec3 size = Vec3::Constant(cubic_box_side(counts, diameters, 0.6));
  const CompressedPacking packing = CompressionPacker(3).pack(per_sphere, size);
  const std::vector<Vec3>& centres = packing.centres;
  const LeesEdwardsBox box(size, 0.0);
  double worst = 0.0;
  std::size_t touching = 0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    for (std::size_t j = i + 1; j < centres.size(); ++j) {
      const double contact = 0.5 * (per_sphere[i] + per_sphere[j]);
      const double overlap = contact - box.minimum_image(centres[i], centres[j]).branch.norm();
      worst = std::max(worst, overlap / std::min(per_sphere[i], per_sphere[j]));
      touching += overlap > 0.0;
    }
  }
  // Below jamming (phi_J ~ 0.64) the polish removes the overlaps almost entirely.
  EXPECT_LE(worst, CompressionPacker::tolerance);
  EXPECT_NEAR(packing.max_overlap_fraction, worst, 1e-12);
  EXPECT_GT(touching, 0u);
  EXPECT_EQ(CompressionPacker(3).pack(per_sphere, size).centres, centres);  // same seed, same packing
}

TEST(CompressionPacker, ReachesItsLimitByHalvingTheGrowthStepNearJamming) {
  // phi = 0.65 is beyond where 2% growth steps jam (~0.645 for this mixture); the halved steps
  // must get there with every overlap within the tolerance.
  const std::vector<double> diameters{1.0, 1.4};
  const std::vector<std::size_t> counts = species_counts(150, diameters, {});
  std::vector<double> per_sphere;
  for (std::size_t k = 0; k < counts.size(); ++k) per_sphere.insert(per_sphere.end(), counts[k], diameters[k]);
  const Vec3 size = Vec3::Constant(cubic_box_side(counts, diameters, CompressionPacker::reachable_volume_fraction));
  const CompressedPacking packing = CompressionPacker(1).pack(per_sphere, size);
  const LeesEdwardsBox box(size, 0.0);
  double worst = 0.0;
  for (std::size_t i = 0; i < per_sphere.size(); ++i) {
    for (std::size_t j = i + 1; j < per_sphere.size(); ++j) {
      const double contact = 0.5 * (per_sphere[i] + per_sphere[j]);
      const double overlap = contact - box.minimum_image(packing.centres[i], packing.centres[j]).branch.norm();
      worst = std::max(worst, overlap / std::min(per_sphere[i], per_sphere[j]));
    }
  }
  EXPECT_LE(worst, CompressionPacker::tolerance);
  EXPECT_GT(worst, CompressionPacker::polish_tolerance);  // above jamming: overlaps remain
  EXPECT_NEAR(packing.max_overlap_fraction, worst, 1e-12);
}

}  // namespace
}  // namespace thicket::physics
