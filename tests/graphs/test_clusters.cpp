#include "thicket/graphs/clusters.hpp"

#include <gtest/gtest.h>

#include "hand_made_network.hpp"

namespace thicket::graphs {
namespace {

// A chain 0-1-2, a pair 3-4 and a rattler 5.
TEST(Clusters, ChainPairAndRattler) {
  const ForceNetwork network = testing::network_of_pairs(6, {{0, 1}, {1, 2}, {3, 4}});
  const ClusterStatistics statistics = cluster_statistics(network);
  EXPECT_EQ(statistics.cluster_sizes, (std::vector<std::size_t>{3, 2}));
  EXPECT_EQ(statistics.rattlers, 1u);
  EXPECT_EQ(statistics.grains, 6u);
  EXPECT_DOUBLE_EQ(statistics.largest_cluster_fraction, 3.0 / 6.0);
  EXPECT_EQ(cluster_size_distribution(statistics), (std::map<std::size_t, std::size_t>{{2, 1}, {3, 1}}));

  const ComponentLabels labels = connected_components(network);
  EXPECT_EQ(labels.count, 3u);
  EXPECT_EQ(labels.of_grain[0], labels.of_grain[2]);
  EXPECT_NE(labels.of_grain[0], labels.of_grain[3]);
  EXPECT_NE(labels.of_grain[5], labels.of_grain[3]);
}

// On a view the weak contact 1-2 is gone: the strong network splits into two pairs and grain 5
// (only weakly held) becomes a rattler of the strong network.
TEST(Clusters, OnAStrongViewWeakContactsDoNotJoin) {
  // Forces 3, 1, 3, 1 on 0-1, 1-2, 2-3, 4-5: <F_n> = 2, theta 1.5, 0.5, 1.5, 0.5.
  const ForceNetwork network = testing::network_of(6, std::vector<ContactRecord>{
                                                          {.i = 0, .j = 1, .normal_contact = 3.0},
                                                          {.i = 1, .j = 2, .normal_contact = 1.0},
                                                          {.i = 2, .j = 3, .normal_contact = 3.0},
                                                          {.i = 4, .j = 5, .normal_contact = 1.0},
                                                      });
  const ClusterStatistics whole = cluster_statistics(network);
  EXPECT_EQ(whole.cluster_sizes, (std::vector<std::size_t>{4, 2}));
  EXPECT_EQ(whole.rattlers, 0u);
  const ClusterStatistics strong = cluster_statistics(strong_network(network));
  EXPECT_EQ(strong.cluster_sizes, (std::vector<std::size_t>{2, 2}));
  EXPECT_EQ(strong.rattlers, 2u);
  EXPECT_DOUBLE_EQ(strong.largest_cluster_fraction, 2.0 / 6.0);
}

TEST(Clusters, NoContactsMeansOnlyRattlers) {
  const ClusterStatistics statistics = cluster_statistics(testing::network_of(3, std::vector<ContactRecord>{}));
  EXPECT_TRUE(statistics.cluster_sizes.empty());
  EXPECT_EQ(statistics.rattlers, 3u);
  EXPECT_DOUBLE_EQ(statistics.largest_cluster_fraction, 0.0);
}

}  // namespace
}  // namespace thicket::graphs
