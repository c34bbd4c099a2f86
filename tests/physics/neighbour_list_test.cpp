#include "thicket/physics/neighbour_list.hpp"

#include <algorithm>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "test_systems.hpp"
#include "thicket/physics/cell_grid.hpp"

namespace thicket::physics {
namespace {

using PairSet = std::set<std::pair<std::uint32_t, std::uint32_t>>;

struct Cloud {
  std::vector<Vec3> positions;
  std::vector<double> radii;
};

// Random (overlapping) bidisperse spheres filling the box uniformly.
Cloud random_cloud(std::size_t n, const Vec3& size, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  Cloud cloud;
  for (std::size_t k = 0; k < n; ++k) {
    cloud.positions.emplace_back(testing::unit_random(engine) * size.x(), testing::unit_random(engine) * size.y(),
                                 testing::unit_random(engine) * size.z());
    cloud.radii.push_back(k % 3 == 0 ? 0.7 : 0.5);
  }
  return cloud;
}

PairSet brute_force(const Cloud& cloud, const LeesEdwardsBox& box, double extra) {
  PairSet pairs;
  for (std::uint32_t i = 0; i < cloud.positions.size(); ++i) {
    for (std::uint32_t j = i + 1; j < cloud.positions.size(); ++j) {
      const double listed = cloud.radii[i] + cloud.radii[j] + extra;
      if (box.minimum_image(cloud.positions[i], cloud.positions[j]).branch.norm() < listed) pairs.insert({i, j});
    }
  }
  return pairs;
}

PairSet listed(const NeighbourList& list) {
  PairSet pairs;
  for (const NeighbourPair& p : list.pairs()) {
    EXPECT_LT(p.i, p.j);
    EXPECT_TRUE(pairs.insert({p.i, p.j}).second) << "pair listed twice: " << p.i << ", " << p.j;
  }
  return pairs;
}

struct Geometry {
  Vec3 size;
  double offset;
};

class NeighbourListAgainstBruteForce : public ::testing::TestWithParam<Geometry> {};

TEST_P(NeighbourListAgainstBruteForce, FindsExactlyThePairsOfTheBruteForceSearch) {
  const Geometry geometry = GetParam();
  const LeesEdwardsBox box(geometry.size, 1.0, geometry.offset);
  const double reach = 0.05;
  const double skin = 0.3;
  const Cloud cloud = random_cloud(static_cast<std::size_t>(0.8 * geometry.size.prod()), geometry.size, 11);
  NeighbourList list(reach, skin);
  list.build(cloud.positions, cloud.radii, box);
  const PairSet expected = brute_force(cloud, box, reach + skin);
  EXPECT_FALSE(expected.empty());
  EXPECT_EQ(listed(list), expected);
}

// Offsets 0, between cells, and near Lx; boxes with many cells and with fewer than 3 cells in
// y (searched whole) or in x; cutoff here is 1.4 + 0.35 = 1.75.
INSTANTIATE_TEST_SUITE_P(Boxes, NeighbourListAgainstBruteForce,
                         ::testing::Values(Geometry{Vec3(12, 10, 9), 0.0}, Geometry{Vec3(12, 10, 9), 3.7},
                                           Geometry{Vec3(12, 10, 9), 11.95}, Geometry{Vec3(9, 3.6, 8), 2.2},
                                           Geometry{Vec3(3.6, 9, 8), 1.3}, Geometry{Vec3(7.1, 7.1, 3.6), 6.9}));

TEST(NeighbourList, RefusesABoxSmallerThanTwiceTheCutoff) {
  const LeesEdwardsBox box(Vec3(3.0, 10, 10), 1.0);
  const Cloud cloud = random_cloud(20, box.size(), 1);
  NeighbourList list(0.0, 0.3);
  EXPECT_THROW(list.build(cloud.positions, cloud.radii, box), std::invalid_argument);
}

TEST(NeighbourList, ListsEachPairWithTheImageThatGivesItsMinimumImageSeparation) {
  const LeesEdwardsBox box(Vec3(12, 10, 9), 1.0, 3.7);
  const Cloud cloud = random_cloud(300, box.size(), 4);
  NeighbourList list(0.05, 0.3);
  list.build(cloud.positions, cloud.radii, box);
  const PairFrame frame = list.frame(box);
  for (const NeighbourPair& pair : list.pairs()) {
    const Vec3 through_frame = frame.separation(cloud.positions[pair.i], cloud.positions[pair.j], pair.image);
    const MinimumImage expected = box.minimum_image(cloud.positions[pair.i], cloud.positions[pair.j]);
    // The same sum in another order: equal to the rounding of adding a box length (~12 ulp(1)).
    EXPECT_LT((through_frame - expected.branch).norm(), 1e-14);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(pair.image[static_cast<std::size_t>(c)], expected.image[static_cast<std::size_t>(c)]);
  }
}

TEST(NeighbourList, CountsOnlyTheMotionRelativeToTheFlowAndTheShearOfTheCutoff) {
  // Rule: rebuild when 2 max|C_i| + gdot t cutoff >= skin, C_i the displacement relative to
  // the flow. Here gdot = 1, skin 0.4, cutoff = 2 a_max + skin = 1.8.
  LeesEdwardsBox box(Vec3(10, 10, 10), 1.0);
  const Cloud cloud = random_cloud(50, box.size(), 2);
  NeighbourList list(0.0, 0.4);
  list.build(cloud.positions, cloud.radii, box);
  EXPECT_FALSE(list.needs_rebuild(box));
  std::vector<Vec3> velocities(cloud.positions.size(), Vec3::Zero());
  // Every particle moves with the flow (affine transport, 0 to 10 per unit time: no count),
  // and particle 7 also at 0.1 across it.
  for (std::size_t k = 0; k < velocities.size(); ++k) velocities[k] = Vec3(cloud.positions[k].y(), 0.0, 0.0);
  velocities[7].y() = 0.1;
  list.add_displacements(cloud.positions, velocities, 1.0, 1.0);  // 2 * 0.1 < 0.4
  EXPECT_FALSE(list.needs_rebuild(box));
  box.advance(0.1);  // 0.2 + 0.1 * 1.8 = 0.38 < 0.4
  EXPECT_FALSE(list.needs_rebuild(box));
  box.advance(0.012);  // 0.2 + 0.112 * 1.8 = 0.4016 >= 0.4
  EXPECT_TRUE(list.needs_rebuild(box));
}

TEST(CellGrid, VisitsEachCellAtMostOncePerQuery) {
  for (const Vec3& size : {Vec3(10, 10, 10), Vec3(10, 2.5, 10), Vec3(2.5, 10, 2.5)}) {
    const CellGrid grid(size, 1.2);
    const LeesEdwardsBox box(size, 1.0, 0.37 * size.x());
    std::vector<std::uint32_t> cells;
    std::mt19937_64 engine(5);
    for (int trial = 0; trial < 200; ++trial) {
      const Vec3 point(testing::unit_random(engine) * size.x(), testing::unit_random(engine) * size.y(),
                       testing::unit_random(engine) * size.z());
      grid.cells_near(point, 1.2, box, cells);
      std::vector<std::uint32_t> sorted = cells;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
    }
  }
}

}  // namespace
}  // namespace thicket::physics
