#include "thicket/graphs/force_network.hpp"

#include <gtest/gtest.h>

namespace thicket::graphs {
namespace {

// Five grains: a chain 0-1-2, a pair 3-4 and no rattler; then grain 5 alone.
TEST(ForceNetwork, OneVertexPerGrainOneEdgePerContact) {
  const std::vector<std::uint64_t> ids{10, 11, 12, 13, 14, 15};
  const std::vector<double> radii(6, 0.5);
  std::vector<ContactRecord> contacts(3);
  contacts[0] = {.i = 0, .j = 1, .normal_contact = 1.0};
  contacts[1] = {.i = 1, .j = 2, .normal_contact = 3.0};
  contacts[2] = {.i = 3, .j = 4, .normal_contact = 2.0};
  const std::vector<std::uint8_t> species(6, 0);
  SnapshotView view;
  view.set_particles(ids, radii, species);
  view.set_contacts(contacts);

  const ForceNetwork network = build_force_network(view);
  EXPECT_EQ(boost::num_vertices(network), 6u);
  EXPECT_EQ(boost::num_edges(network), 3u);
  EXPECT_EQ(network[5].id, 15u);

  // theta = F_n / <F_n> with <F_n> = 2: the edge 1-2 carries theta 1.5.
  const auto [edge, found] = boost::edge(1, 2, network);
  ASSERT_TRUE(found);
  EXPECT_DOUBLE_EQ(network[edge].theta, 1.5);
  // The edge remembers which grain its branch and image are seen from.
  EXPECT_EQ(network[edge].from_grain, 1u);
}

}  // namespace
}  // namespace thicket::graphs
