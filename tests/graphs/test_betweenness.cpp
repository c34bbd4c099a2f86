#include "thicket/graphs/betweenness.hpp"

#include <gtest/gtest.h>

#include "hand_made_network.hpp"

namespace thicket::graphs {
namespace {

// Star: centre 0 and leaves 1..4. Every one of the C(4,2) = 6 leaf pairs has its single shortest
// path through the centre; leaves lie on no path between others.
TEST(Betweenness, StarCentreCarriesEveryLeafPair) {
  const std::vector<double> b = betweenness_centrality(testing::network_of_pairs(5, {{0, 1}, {0, 2}, {0, 3}, {0, 4}}));
  EXPECT_DOUBLE_EQ(b[0], 6.0);
  for (std::size_t leaf = 1; leaf < 5; ++leaf) EXPECT_DOUBLE_EQ(b[leaf], 0.0);
}

// Square 0-1-2-3-0: the pair {0, 2} has two shortest paths, via 1 and via 3, so each carries 1/2.
TEST(Betweenness, SplitShortestPathsShareTheCredit) {
  const std::vector<double> b = betweenness_centrality(testing::network_of_pairs(4, {{0, 1}, {1, 2}, {2, 3}, {0, 3}}));
  for (const double value : b) EXPECT_DOUBLE_EQ(value, 0.5);
}

// On a view the filtered contacts are not paths: the square with a weak contact 0-3 is a path
// 0-1-2-3 (F = 2, 2, 2, 0.5: <F> = 1.625), where 1 lies between {0,2} and {0,3}.
TEST(Betweenness, OnAViewOnlyItsContactsArePaths) {
  const ForceNetwork network = testing::network_of(4, std::vector<ContactRecord>{
                                                          {.i = 0, .j = 1, .normal_contact = 2.0},
                                                          {.i = 1, .j = 2, .normal_contact = 2.0},
                                                          {.i = 2, .j = 3, .normal_contact = 2.0},
                                                          {.i = 0, .j = 3, .normal_contact = 0.5},
                                                      });
  EXPECT_EQ(betweenness_centrality(strong_network(network)), (std::vector<double>{0.0, 2.0, 2.0, 0.0}));
}

}  // namespace
}  // namespace thicket::graphs
