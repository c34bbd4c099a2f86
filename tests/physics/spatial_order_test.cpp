#include "thicket/physics/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "test_systems.hpp"

namespace thicket::physics {
namespace {

TEST(SpatialOrder, IsAPermutationBySlabAcrossTheGradientThenXThenZ) {
  const Vec3 box(10.0, 8.0, 6.0);
  std::mt19937_64 engine(3);
  std::vector<Vec3> positions;
  for (int k = 0; k < 500; ++k) {
    positions.emplace_back(testing::unit_random(engine) * box.x(), testing::unit_random(engine) * box.y(),
                           testing::unit_random(engine) * box.z());
  }
  const std::vector<std::size_t> order = spatial_order(positions, box, 2.0);
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], k);
  // Cells of width 2: 5 x 4 x 3; the key (y cell, x cell, z cell) never decreases.
  const auto key = [&](std::size_t k) {
    const Vec3& x = positions[k];
    return std::make_tuple(std::floor(x.y() / 2.0), std::floor(x.x() / 2.0), std::floor(x.z() / 2.0));
  };
  for (std::size_t k = 1; k < order.size(); ++k) EXPECT_LE(key(order[k - 1]), key(order[k])) << k;
}

TEST(SpatialOrder, PutsPositionsOutsideTheBoxInTheCellOfTheirImage) {
  const Vec3 box(4.0, 4.0, 4.0);
  const std::vector<Vec3> positions{Vec3(1, 3.5, 1), Vec3(1, -0.5, 1), Vec3(1, 0.5, 1)};
  // y = -0.5 is y = 3.5 of the box: the same slab as the first, after the third (y = 0.5).
  const std::vector<std::size_t> order = spatial_order(positions, box, 1.0);
  EXPECT_EQ(order, (std::vector<std::size_t>{2, 0, 1}));
}

}  // namespace
}  // namespace thicket::physics
