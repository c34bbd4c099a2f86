#include "thicket/physics/random_insertion_packer.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/species_mix.hpp"

namespace thicket::physics {
namespace {

struct Mix {
  std::vector<double> per_sphere;
  Vec3 box;
};

Mix reference_mix(std::size_t n, double phi) {
  const std::vector<double> diameters{1.0, 1.4};
  const std::vector<std::size_t> counts = species_counts(n, diameters, {});
  Mix mix;
  for (std::size_t k = 0; k < counts.size(); ++k) mix.per_sphere.insert(mix.per_sphere.end(), counts[k], diameters[k]);
  mix.box = Vec3::Constant(cubic_box_side(counts, diameters, phi));
  return mix;
}

TEST(RandomInsertionPacker, ReachesItsAdvertisedVolumeFractionWithoutOverlaps) {
  const Mix mix = reference_mix(500, RandomInsertionPacker::reachable_volume_fraction);
  const std::vector<Vec3> centres = RandomInsertionPacker(42).pack(mix.per_sphere, mix.box);
  ASSERT_EQ(centres.size(), mix.per_sphere.size());
  const LeesEdwardsBox box(mix.box, 0.0);
  double solid = 0.0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    solid += std::numbers::pi / 6.0 * std::pow(mix.per_sphere[i], 3);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(centres[i][c], 0.0);
      EXPECT_LT(centres[i][c], mix.box[c]);
    }
    for (std::size_t j = i + 1; j < centres.size(); ++j) {
      const double contact = 0.5 * (mix.per_sphere[i] + mix.per_sphere[j]);
      ASSERT_GE(box.minimum_image(centres[i], centres[j]).branch.norm(), contact) << i << " and " << j;
    }
  }
  EXPECT_NEAR(solid / box.volume(), RandomInsertionPacker::reachable_volume_fraction, 1e-12);
}

TEST(RandomInsertionPacker, SameSeedSamePackingOtherSeedAnother) {
  const Mix mix = reference_mix(200, 0.2);
  const std::vector<Vec3> a = RandomInsertionPacker(1).pack(mix.per_sphere, mix.box);
  const std::vector<Vec3> b = RandomInsertionPacker(1).pack(mix.per_sphere, mix.box);
  const std::vector<Vec3> c = RandomInsertionPacker(2).pack(mix.per_sphere, mix.box);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(RandomInsertionPacker, ReportsWhenNoPlaceIsLeft) {
  // 40 unit spheres hold more volume (21) than the 2.5^3 box (15.6); a small budget fails fast.
  const std::vector<double> diameters(40, 1.0);
  EXPECT_THROW((void)RandomInsertionPacker(1, 1000).pack(diameters, Vec3::Constant(2.5)), PackingError);
}

}  // namespace
}  // namespace thicket::physics
