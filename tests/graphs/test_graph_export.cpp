#include "thicket/graphs/graph_export.hpp"

#include <sstream>

#include <gtest/gtest.h>

#include "hand_made_network.hpp"

namespace thicket::graphs {
namespace {

// Three grains and three contacts with every property set to a distinct value that needs all
// 17 significant digits (1/3, 0.1, ...), so that a lossy print would show.
ForceNetwork fully_populated() {
  ForceNetwork network(3);
  for (std::size_t k = 0; k < 3; ++k) {
    network[k] = Grain{.id = 9000000000ULL + k,  // beyond 32 bits
                       .radius = 1.0 / 3.0 + static_cast<double>(k),
                       .species = static_cast<std::uint8_t>(k),
                       .position = Vec3(0.1 * static_cast<double>(k + 1), -2.0 / 7.0, 1e-17 * static_cast<double>(k))};
  }
  const std::array<ContactState, 3> states{ContactState::frictionless, ContactState::sticking, ContactState::sliding};
  const std::array<std::pair<std::size_t, std::size_t>, 3> ends{{{0, 1}, {1, 2}, {0, 2}}};
  for (std::size_t c = 0; c < 3; ++c) {
    const double s = static_cast<double>(c + 1);
    Contact contact{.from_grain = ends[c].first,
                    .normal_force = s / 3.0,
                    .normal_contact_force = s / 7.0,
                    .tangential_force = Vec3(s / 11.0, -s / 13.0, s * 1e300),
                    .theta = s / 17.0,
                    .state = states[c],
                    .branch = Vec3(-s / 19.0, s / 23.0, std::nextafter(s, 10.0)),
                    .image = {static_cast<std::int32_t>(c) - 1, 2, -3}};
    boost::add_edge(ends[c].first, ends[c].second, contact, network);
  }
  return network;
}

TEST(GraphExport, GraphMLReadsBackEveryPropertyExactly) {
  const ForceNetwork written = fully_populated();
  std::stringstream file;
  write_force_network_graphml(file, written);
  const ForceNetwork read = read_force_network_graphml(file);

  ASSERT_EQ(boost::num_vertices(read), 3u);
  ASSERT_EQ(boost::num_edges(read), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(read[k].id, written[k].id);
    EXPECT_EQ(read[k].radius, written[k].radius);
    EXPECT_EQ(read[k].species, written[k].species);
    EXPECT_EQ(read[k].position, written[k].position);
  }
  for (const auto edge : boost::make_iterator_range(boost::edges(written))) {
    const auto [read_edge, found] =
        boost::edge(boost::source(edge, written), boost::target(edge, written), read);
    ASSERT_TRUE(found);
    const Contact& a = written[edge];
    const Contact& b = read[read_edge];
    EXPECT_EQ(b.from_grain, a.from_grain);
    EXPECT_EQ(b.normal_force, a.normal_force);
    EXPECT_EQ(b.normal_contact_force, a.normal_contact_force);
    EXPECT_EQ(b.tangential_force, a.tangential_force);
    EXPECT_EQ(b.theta, a.theta);
    EXPECT_EQ(b.state, a.state);
    EXPECT_EQ(b.branch, a.branch);
    EXPECT_EQ(b.image, a.image);
  }
}

TEST(GraphExport, GraphMLDeclaresNumericTypesAndStateNames) {
  std::stringstream file;
  write_force_network_graphml(file, fully_populated());
  const std::string text = file.str();
  EXPECT_NE(text.find(R"(attr.name="theta" attr.type="double")"), std::string::npos);
  EXPECT_NE(text.find(R"(attr.name="image_x" attr.type="int")"), std::string::npos);
  EXPECT_NE(text.find(R"(attr.name="id" attr.type="long")"), std::string::npos);
  EXPECT_NE(text.find(">sticking<"), std::string::npos);
}

TEST(GraphExport, AViewExportsOnlyItsContacts) {
  const ForceNetwork network = fully_populated();  // theta = 1/17, 2/17, 3/17
  std::stringstream file;
  write_force_network_graphml(file, network_above(network, 2.5 / 17.0));
  const ForceNetwork read = read_force_network_graphml(file);
  EXPECT_EQ(boost::num_vertices(read), 3u);
  ASSERT_EQ(boost::num_edges(read), 1u);
  EXPECT_TRUE(boost::edge(0, 2, read).second);
}

TEST(GraphExport, DotNamesGrainsByIdAndLinksThem) {
  std::stringstream file;
  write_force_network_dot(file, fully_populated());
  const std::string text = file.str();
  EXPECT_EQ(text.rfind("graph G {", 0), 0u);
  EXPECT_NE(text.find("9000000000--9000000001"), std::string::npos);
  EXPECT_NE(text.find("state=sliding"), std::string::npos);
}

}  // namespace
}  // namespace thicket::graphs
