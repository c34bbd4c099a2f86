#include "thicket/physics/species_mix.hpp"

#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

namespace thicket::physics {
namespace {

TEST(SpeciesMix, ReferenceSceneIsThePapers1372SmallAnd500Large) {
  // Equal volumes at d = 1 and 1.4: N_s / N_l = 1.4^3 = 2.744 and 1372 / 500 = 2.744 exactly.
  const std::vector<double> diameters{1.0, 1.4};
  const std::vector<std::size_t> counts = species_counts(1872, diameters, {});
  ASSERT_EQ(counts.size(), 2u);
  EXPECT_EQ(counts[0], 1372u);
  EXPECT_EQ(counts[1], 500u);
}

TEST(SpeciesMix, CountsFollowTheVolumeRatiosAndSumToN) {
  // n_k ~ ratio_k / d_k^3 = 1/1 and 16/8: 10/3 and 20/3 of 10 spheres, rounded by largest
  // remainder to 3 and 7.
  const std::vector<double> diameters{1.0, 2.0};
  const std::vector<double> ratios{1.0, 16.0};
  const std::vector<std::size_t> counts = species_counts(10, diameters, ratios);
  EXPECT_EQ(counts[0], 3u);
  EXPECT_EQ(counts[1], 7u);
  for (std::size_t n : {1u, 2u, 7u, 999u}) {
    const auto c = species_counts(n, std::vector<double>{1.0, 1.2, 1.4}, {});
    EXPECT_EQ(std::accumulate(c.begin(), c.end(), std::size_t{0}), n);
  }
}

TEST(SpeciesMix, ExtremeRatiosAndDiametersGiveFiniteFractionsAndCountsInAnyOrder) {
  // share / d^3 overflows here (1e307 / 1e-3), or underflows (1e-300 / 1e30): the fractions stay
  // finite and sum to 1, and the counts still sum to N with all of them in the heavy species.
  const std::vector<double> diameters{0.1, 1.0e10};
  const std::vector<double> ratios{1.0e307, 1.0e-300};
  const std::vector<double> fractions = species_number_fractions(diameters, ratios);
  EXPECT_TRUE(std::isfinite(fractions[0]) && std::isfinite(fractions[1]));
  EXPECT_NEAR(fractions[0] + fractions[1], 1.0, 1e-15);
  const std::vector<std::size_t> counts = species_counts(200, diameters, ratios);
  EXPECT_EQ(counts[0], 200u);
  EXPECT_EQ(counts[1], 0u);
  // Listing the species the other way round gives the same counts, ties included.
  for (const std::size_t n : {1u, 3u, 101u}) {
    const auto forward = species_counts(n, std::vector<double>{1.0, 2.0}, std::vector<double>{1.0, 8.0});
    const auto backward = species_counts(n, std::vector<double>{2.0, 1.0}, std::vector<double>{8.0, 1.0});
    EXPECT_EQ(forward[0], backward[1]) << n;
    EXPECT_EQ(forward[1], backward[0]) << n;
  }
}

TEST(SpeciesMix, CubicBoxHoldsTheVolumeFraction) {
  const std::vector<double> diameters{1.0, 1.4};
  const std::vector<std::size_t> counts{1372, 500};
  const double side = cubic_box_side(counts, diameters, 0.5);
  const double solid = (1372.0 + 500.0 * 1.4 * 1.4 * 1.4) * std::numbers::pi / 6.0;
  EXPECT_NEAR(solid / (side * side * side), 0.5, 1e-14);
}

}  // namespace
}  // namespace thicket::physics
