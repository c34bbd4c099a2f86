// Degree distribution, clustering, cycle rank and k-cores on small graphs counted by hand.
#include <gtest/gtest.h>

#include "hand_made_network.hpp"
#include "thicket/graphs/clustering.hpp"
#include "thicket/graphs/cycle_rank.hpp"
#include "thicket/graphs/degrees.hpp"
#include "thicket/graphs/k_cores.hpp"

namespace thicket::graphs {
namespace {

// A triangle 0-1-2 with a pendant grain 3 on grain 2.
ForceNetwork triangle_with_pendant() { return testing::network_of_pairs(4, {{0, 1}, {1, 2}, {0, 2}, {2, 3}}); }

TEST(Degrees, TriangleWithPendant) {
  // Degrees 2, 2, 3, 1.
  EXPECT_EQ(degree_histogram(triangle_with_pendant()), (std::vector<std::size_t>{0, 1, 2, 1}));
}

TEST(Clustering, TriangleWithPendant) {
  const Clustering c = clustering(triangle_with_pendant());
  EXPECT_EQ(c.triangles, 1u);
  // Triples centred on 0, 1, 2: 1 + 1 + 3 = 5; C = 3 * 1 / 5.
  EXPECT_EQ(c.connected_triples, 5u);
  EXPECT_DOUBLE_EQ(c.global, 3.0 / 5.0);
  // C_0 = C_1 = 1, C_2 = 1/3; grain 3 has one neighbour and no local coefficient.
  EXPECT_EQ(c.grains_with_local, 3u);
  EXPECT_DOUBLE_EQ(c.mean_local, (1.0 + 1.0 + 1.0 / 3.0) / 3.0);
}

TEST(Clustering, ParallelContactsCountOnceAndTreesHaveNone) {
  // The triangle's edge 0-1 doubled (two images) is still one triangle.
  const Clustering doubled = clustering(testing::network_of_pairs(3, {{0, 1}, {0, 1}, {1, 2}, {0, 2}}));
  EXPECT_EQ(doubled.triangles, 1u);
  EXPECT_DOUBLE_EQ(doubled.global, 1.0);
  const Clustering star = clustering(testing::network_of_pairs(4, {{0, 1}, {0, 2}, {0, 3}}));
  EXPECT_EQ(star.triangles, 0u);
  EXPECT_EQ(star.connected_triples, 3u);
  EXPECT_DOUBLE_EQ(star.global, 0.0);
}

TEST(CycleRank, CountsIndependentCycles) {
  // 4 contacts, 4 grains, 1 component: one cycle (the triangle).
  EXPECT_EQ(cycle_rank(triangle_with_pendant()), 1u);
  // Complete graph K4 (6 contacts) plus a rattler: 6 - 5 + 2 = 3.
  EXPECT_EQ(cycle_rank(testing::network_of_pairs(5, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}})), 3u);
  // A forest has none.
  EXPECT_EQ(cycle_rank(testing::network_of_pairs(5, {{0, 1}, {1, 2}, {3, 4}})), 0u);
}

TEST(CycleRank, OnAViewCountsOnlyItsContacts) {
  // Triangle whose edge 0-2 is weak: F = 2, 2, 0.5 -> <F> = 1.5, theta 4/3, 4/3, 1/3.
  const ForceNetwork network = testing::network_of(3, std::vector<ContactRecord>{
                                                          {.i = 0, .j = 1, .normal_contact = 2.0},
                                                          {.i = 1, .j = 2, .normal_contact = 2.0},
                                                          {.i = 0, .j = 2, .normal_contact = 0.5},
                                                      });
  EXPECT_EQ(cycle_rank(network), 1u);
  EXPECT_EQ(cycle_rank(strong_network(network)), 0u);
}

// K4 on 0..3 (3-core); a triangle 4-5-6 hung on grain 0 by the contact 0-4 (2-core: after the
// triangle's grains 5 and 6 go, 4 keeps only 0); a pendant 7 on 6 (1-core); a rattler 8.
TEST(KCores, KnownTwoAndThreeCores) {
  const ForceNetwork network = testing::network_of_pairs(
      9, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {0, 4}, {4, 5}, {5, 6}, {4, 6}, {6, 7}});
  EXPECT_EQ(core_numbers(network), (std::vector<std::size_t>{3, 3, 3, 3, 2, 2, 2, 1, 0}));
}

}  // namespace
}  // namespace thicket::graphs
