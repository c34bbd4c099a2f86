#include "thicket/physics/neighbour_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <sys/resource.h>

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
  double spheres_per_volume = 0.8;  // 0.01: the grid finds its cells through a hash map
};

class NeighbourListAgainstBruteForce : public ::testing::TestWithParam<Geometry> {};

TEST_P(NeighbourListAgainstBruteForce, FindsExactlyThePairsOfTheBruteForceSearch) {
  const Geometry geometry = GetParam();
  const LeesEdwardsBox box(geometry.size, 1.0, geometry.offset);
  const double reach = 0.05;
  const double skin = 0.3;
  const Cloud cloud =
      random_cloud(static_cast<std::size_t>(geometry.spheres_per_volume * geometry.size.prod()), geometry.size, 11);
  NeighbourList list(reach, skin);
  list.build(cloud.positions, cloud.radii, box);
  const PairSet expected = brute_force(cloud, box, reach + skin);
  EXPECT_FALSE(expected.empty());
  EXPECT_EQ(listed(list), expected);
}

// Offsets 0, between cells, and near Lx; boxes with many cells and with fewer than 3 cells in
// y (searched whole) or in x; cutoff here is 1.4 + 0.35 = 1.75. The last three are dilute:
// more than CellGrid::dense_cells_per_particle cells per sphere, so the cells are hashed.
INSTANTIATE_TEST_SUITE_P(Boxes, NeighbourListAgainstBruteForce,
                         ::testing::Values(Geometry{Vec3(12, 10, 9), 0.0}, Geometry{Vec3(12, 10, 9), 3.7},
                                           Geometry{Vec3(12, 10, 9), 11.95}, Geometry{Vec3(9, 3.6, 8), 2.2},
                                           Geometry{Vec3(3.6, 9, 8), 1.3}, Geometry{Vec3(7.1, 7.1, 3.6), 6.9},
                                           Geometry{Vec3(40, 36, 30), 13.3, 0.01},
                                           Geometry{Vec3(40, 3.6, 30), 27.1, 0.01},
                                           Geometry{Vec3(3.6, 36, 30), 1.1, 0.01}));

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
    // A particle in every cell, so every cell a query covers is listed; with the dense and
    // the hashed table (0 expected particles).
    for (const std::size_t expected : {std::size_t{1000}, std::size_t{0}}) {
      CellGrid grid(size, 1.2, expected);
      EXPECT_EQ(grid.hashed(), expected == 0);
      const std::array<std::int32_t, 3> counts = grid.counts();
      std::uint32_t index = 0;
      for (std::int32_t cx = 0; cx < counts[0]; ++cx) {
        for (std::int32_t cy = 0; cy < counts[1]; ++cy) {
          for (std::int32_t cz = 0; cz < counts[2]; ++cz) {
            grid.insert(index++, Vec3((cx + 0.5) * size.x() / counts[0], (cy + 0.5) * size.y() / counts[1],
                                      (cz + 0.5) * size.z() / counts[2]));
          }
        }
      }
      EXPECT_EQ(grid.occupied_cells(), index);
      const LeesEdwardsBox box(size, 1.0, 0.37 * size.x());
      std::vector<std::uint32_t> cells;
      std::mt19937_64 engine(5);
      for (int trial = 0; trial < 200; ++trial) {
        const Vec3 point(testing::unit_random(engine) * size.x(), testing::unit_random(engine) * size.y(),
                         testing::unit_random(engine) * size.z());
        grid.cells_near(point, 1.2, box, cells);
        EXPECT_FALSE(cells.empty());
        std::vector<std::uint32_t> sorted = cells;
        std::sort(sorted.begin(), sorted.end());
        EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());
      }
    }
  }
}

// Issue 15, finding 10: a dense grid over a 1000^3 box (6.6e8 cell lists of 24 bytes, 16 GB)
// does not fit in memory. Two spheres touching through the sheared y boundary and one far
// away, listed in a child process limited to 1 GiB of address space, so that a structure that
// grows with the box fails at once instead of taking the machine's memory.
bool lists_the_one_near_pair_in_a_huge_box() {
  const double offset = 250.3;
  const LeesEdwardsBox box(Vec3(1000, 1000, 1000), 1.0, offset);
  // Sphere 1's image above the box is at (x_1 + offset, y_1 + 1000): 0.5 from sphere 0.
  const std::vector<Vec3> positions{Vec3(600.0, 999.8, 500.0), Vec3(600.3 - offset, 0.2, 500.0),
                                    Vec3(10.0, 400.0, 900.0)};
  const std::vector<double> radii{0.5, 0.5, 0.5};
  NeighbourList list(0.0, 0.15);
  list.build(positions, radii, box);
  if (list.pairs().size() != 1) return false;
  const NeighbourPair& pair = list.pairs()[0];
  const Vec3 separation = list.frame(box).separation(positions[0], positions[1], pair.image);
  return pair.i == 0 && pair.j == 1 && pair.image == std::array<std::int8_t, 3>{0, 1, 0} &&
         std::abs(separation.norm() - 0.5) < 1e-12;
}

// The child: exits 0 if the list is right, 1 if not, 2 if the limit cannot be set.
[[noreturn]] void list_a_huge_box_within_a_gibibyte() {
  constexpr rlim_t gibibyte = rlim_t{1} << 30;
  const rlimit limit{gibibyte, gibibyte};
  if (setrlimit(RLIMIT_AS, &limit) != 0) std::_Exit(2);
  std::_Exit(lists_the_one_near_pair_in_a_huge_box() ? 0 : 1);
}

TEST(NeighbourList, ListsAFewSpheresInAHugeBoxWithinAGibibyte) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves far more address space than the limit";
#endif
  GTEST_FLAG_SET(death_test_style, "threadsafe");  // a fresh process, not a fork of this one
  EXPECT_EXIT(list_a_huge_box_within_a_gibibyte(), ::testing::ExitedWithCode(0), "");
}

TEST(CellGrid, StoresOnlyTheCellsThatHoldParticles) {
  // 10^9 cells of width 1; three particles, two of them in one cell.
  const Vec3 size(1000, 1000, 1000);
  CellGrid grid(size, 1.0, 3);
  EXPECT_TRUE(grid.hashed());
  EXPECT_EQ(grid.counts(), (std::array<std::int32_t, 3>{1000, 1000, 1000}));
  EXPECT_EQ(grid.occupied_cells(), 0U);
  grid.insert(0, Vec3(0.2, 999.5, 0.5));
  grid.insert(1, Vec3(0.7, 999.9, 0.1));
  grid.insert(2, Vec3(500.5, 0.5, 999.5));
  EXPECT_EQ(grid.occupied_cells(), 2U);

  // From (999.9, 0.3, 0.5) with the box unsheared, the cell of 0 and 1 is one across the x and
  // the y boundary (the layer below is the top one); particle 2 is far.
  const LeesEdwardsBox box(size, 1.0);
  std::vector<std::uint32_t> cells;
  grid.cells_near(Vec3(999.9, 0.3, 0.5), 1.0, box, cells);
  ASSERT_EQ(cells.size(), 1U);
  const std::span<const std::uint32_t> members = grid.members(cells[0]);
  EXPECT_EQ(std::vector<std::uint32_t>(members.begin(), members.end()), (std::vector<std::uint32_t>{0, 1}));
  grid.cells_near(Vec3(500.0, 999.9, 999.0), 1.0, box, cells);  // 2, through the top and z
  ASSERT_EQ(cells.size(), 1U);
  EXPECT_EQ(grid.members(cells[0]).front(), 2U);
  grid.cells_near(Vec3(300.0, 300.0, 300.0), 1.0, box, cells);
  EXPECT_TRUE(cells.empty());

  grid.clear();
  EXPECT_EQ(grid.occupied_cells(), 0U);
}

}  // namespace
}  // namespace thicket::physics
