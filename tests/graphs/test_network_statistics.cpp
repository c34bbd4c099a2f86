#include "thicket/graphs/network_statistics.hpp"

#include <gtest/gtest.h>

namespace thicket::graphs {
namespace {

// A triangle 0-1-2 (strong edges theta > 1 on 0-1 only), a pendant 2-3, and grain 4 alone.
// By hand: E = 4, grains in contact 4, one cluster of 4 of 5 grains, one triangle, global
// clustering 3 * 1 / (1 + 1 + 3 + 0) = 3/5, cycle rank 4 - 5 + 2 = 1, max core 2, no wrapping.
ForceNetwork triangle_with_pendant() {
  std::vector<std::uint64_t> ids{0, 1, 2, 3, 4};
  std::vector<double> radii(5, 0.5);
  std::vector<ContactRecord> contacts(4);
  contacts[0] = {.i = 0, .j = 1, .normal_contact = 4.0};
  contacts[1] = {.i = 1, .j = 2, .normal_contact = 1.0};
  contacts[2] = {.i = 0, .j = 2, .normal_contact = 1.0};
  contacts[3] = {.i = 2, .j = 3, .normal_contact = 2.0};
  const std::vector<std::uint8_t> species(5, 0);
  SnapshotView view;
  view.set_particles(ids, radii, species);
  view.set_contacts(contacts);
  return build_force_network(view);
}

TEST(NetworkStatistics, TriangleWithPendantByHand) {
  const ForceNetwork network = triangle_with_pendant();
  const NetworkStatistics s = network_statistics(network);
  EXPECT_EQ(s.edges, 4u);
  EXPECT_EQ(s.vertices_in_contact, 4u);
  EXPECT_EQ(s.components, 1u);
  EXPECT_DOUBLE_EQ(s.largest_cluster_fraction, 0.8);
  EXPECT_EQ(s.triangles, 1u);
  EXPECT_DOUBLE_EQ(s.clustering, 0.6);
  EXPECT_EQ(s.cycle_rank, 1u);
  EXPECT_EQ(s.max_core, 2u);
  EXPECT_EQ(s.percolates, (std::array<bool, 3>{false, false, false}));
  EXPECT_EQ(s.named_values().size(), 11u);
}

TEST(NetworkStatistics, StrongSubnetworkIsTheViewAboveTheMeanForce) {
  // <F_n> = 2: only 0-1 (theta 2) is strong; 2-3 has theta exactly 1, which is weak.
  const ForceNetwork network = triangle_with_pendant();
  const NetworkStatistics strong = network_statistics(named_subnetwork(network, "strong"));
  EXPECT_EQ(strong.edges, 1u);
  EXPECT_EQ(strong.vertices_in_contact, 2u);
  EXPECT_EQ(strong.triangles, 0u);
  EXPECT_DOUBLE_EQ(strong.largest_cluster_fraction, 0.4);
  const NetworkStatistics weak = network_statistics(named_subnetwork(network, "weak"));
  EXPECT_EQ(weak.edges, 3u);
  EXPECT_THROW((void)named_subnetwork(network, "medium"), std::invalid_argument);
}

}  // namespace
}  // namespace thicket::graphs
