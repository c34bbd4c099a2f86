#include "thicket/graphs/subnetworks.hpp"

#include <gtest/gtest.h>

#include "hand_made_network.hpp"

namespace thicket::graphs {
namespace {

// Four contacts on a chain 0-1-2-3-4 with normal forces 1, 2, 3, 6: <F_n> = 3, so theta is
// 1/3, 2/3, 1, 2; states frictionless, sticking, sliding, sliding.
ForceNetwork four_contact_chain() {
  return testing::network_of(5, std::vector<ContactRecord>{
                                    {.i = 0, .j = 1, .normal_contact = 1.0, .state = ContactState::frictionless},
                                    {.i = 1, .j = 2, .normal_contact = 2.0, .state = ContactState::sticking},
                                    {.i = 2, .j = 3, .normal_contact = 3.0, .state = ContactState::sliding},
                                    {.i = 3, .j = 4, .normal_contact = 6.0, .state = ContactState::sliding},
                                });
}

bool has_edge(const ForceSubnetwork& view, std::size_t u, std::size_t v) { return boost::edge(u, v, view).second; }

TEST(Subnetworks, StrongIsThetaAboveOneAndWeakTheRest) {
  const ForceNetwork network = four_contact_chain();
  const ForceSubnetwork strong = strong_network(network);
  const ForceSubnetwork weak = weak_network(network);
  // theta = 1 exactly (edge 2-3) is weak: Radjai's strong network is theta > 1.
  EXPECT_EQ(contact_count(strong), 1u);
  EXPECT_TRUE(has_edge(strong, 3, 4));
  EXPECT_EQ(contact_count(weak), 3u);
  EXPECT_TRUE(has_edge(weak, 2, 3));
  EXPECT_FALSE(has_edge(weak, 3, 4));
  EXPECT_EQ(contact_count(network), 4u);
  // A view keeps every grain.
  EXPECT_EQ(boost::num_vertices(strong), 5u);
}

TEST(Subnetworks, FrictionalAndSlidingFollowTheState) {
  const ForceNetwork network = four_contact_chain();
  const ForceSubnetwork frictional = frictional_network(network);
  EXPECT_EQ(contact_count(frictional), 3u);
  EXPECT_FALSE(has_edge(frictional, 0, 1));
  const ForceSubnetwork sliding = sliding_network(network);
  EXPECT_EQ(contact_count(sliding), 2u);
  EXPECT_TRUE(has_edge(sliding, 2, 3));
  EXPECT_TRUE(has_edge(sliding, 3, 4));
}

TEST(Subnetworks, UserThresholdKeepsThetaAboveIt) {
  const ForceNetwork network = four_contact_chain();
  EXPECT_EQ(contact_count(network_above(network, 0.5)), 3u);
  EXPECT_EQ(contact_count(network_above(network, 0.0)), 4u);
  EXPECT_EQ(contact_count(network_above(network, 2.0)), 0u);
}

TEST(Subnetworks, AViewSeesChangesToTheNetworkItViews) {
  ForceNetwork network = four_contact_chain();
  const ForceSubnetwork strong = strong_network(network);
  network[boost::edge(0, 1, network).first].theta = 5.0;
  EXPECT_EQ(contact_count(strong), 2u);
}

}  // namespace
}  // namespace thicket::graphs
