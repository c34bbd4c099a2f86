#include "thicket/observers/force_network_observer.hpp"

#include <gtest/gtest.h>

#include "thicket/framework/memory_sink.hpp"

namespace thicket::observers {
namespace {

Settings params(const std::string& yaml) {
  return SettingsBuilder("test", ".").build(YAML::Load(yaml), *ForceNetworkObserver::info().schema);
}

// A triangle 0-1-2, a pendant 2-3 and a lone grain 4; <F_n> = 2, so only 0-1 (F = 4) is strong.
// By hand for the whole network: 4 edges, 4 grains in contact, one cluster of 4 of 5 grains,
// 1 triangle, clustering 3/5, cycle rank 1, max core 2.
struct TrianglePendant {
  std::vector<std::uint64_t> ids{0, 1, 2, 3, 4};
  std::vector<double> radii = std::vector<double>(5, 0.5);
  std::vector<std::uint8_t> species = std::vector<std::uint8_t>(5, 0);
  std::vector<Vec3> positions{{0, 0, 0}, {1, 0, 0}, {0.5, 0.8, 0}, {0.5, 1.8, 0}, {4, 4, 4}};
  std::vector<ContactRecord> contacts{{.i = 0, .j = 1, .normal_contact = 4.0},
                                      {.i = 1, .j = 2, .normal_contact = 1.0},
                                      {.i = 0, .j = 2, .normal_contact = 1.0},
                                      {.i = 2, .j = 3, .normal_contact = 2.0}};
  SnapshotView view() const {
    SnapshotView v;
    v.set_particles(ids, radii, species);
    v.set_positions(positions);
    v.set_contacts(contacts);
    v.box.size = Vec3(10, 10, 10);
    return v;
  }
};

TEST(ForceNetworkObserver, RecordsTheHandCountedAnalysesPerSubnetwork) {
  ForceNetworkObserver observer(params("{export: graphml}"));
  MemorySink sink;
  const TrianglePendant scene;
  observer.observe(scene.view(), sink);
  const MemorySink& all = sink.child("all");
  EXPECT_EQ(all.dataset("edges").values.at(0), 4.0);
  EXPECT_EQ(all.dataset("vertices_in_contact").values.at(0), 4.0);
  EXPECT_EQ(all.dataset("components").values.at(0), 1.0);
  EXPECT_DOUBLE_EQ(all.dataset("largest_cluster_fraction").values.at(0), 0.8);
  EXPECT_EQ(all.dataset("triangles").values.at(0), 1.0);
  EXPECT_DOUBLE_EQ(all.dataset("clustering").values.at(0), 0.6);
  EXPECT_EQ(all.dataset("cycle_rank").values.at(0), 1.0);
  EXPECT_EQ(all.dataset("max_core").values.at(0), 2.0);
  EXPECT_EQ(all.dataset("percolates_x").values.at(0), 0.0);
  const MemorySink& strong = sink.child("strong");  // on by default
  EXPECT_EQ(strong.dataset("edges").values.at(0), 1.0);
  EXPECT_FALSE(sink.has_child("weak"));
  // Force chains need three aligned, highly stressed grains: this network has none.
  EXPECT_EQ(sink.child("chains").dataset("count").values.at(0), 0.0);
  // The contact list is kept for `thicket graph`, and the GraphML text names every grain.
  EXPECT_TRUE(sink.has_child("snapshot_0"));
  EXPECT_EQ(sink.child("snapshot_0").dataset("i").values.size(), 4u);
  EXPECT_NE(sink.text("graphml_0").find("<graphml"), std::string::npos);

  Summary summary;
  observer.end_run(sink, summary, "force_network");
  const auto& edges = std::get<Summary::Mean>(summary.entries().at("force_network.all.edges"));
  EXPECT_EQ(edges.mean, 4.0);
  EXPECT_TRUE(summary.entries().count("force_network.strong.cycle_rank") == 1);
}

TEST(ForceNetworkObserver, KeepsNothingWhenAskedNot) {
  ForceNetworkObserver observer(params("{keep_contacts: false, strong: false, sliding: true}"));
  MemorySink sink;
  const TrianglePendant scene;
  observer.observe(scene.view(), sink);
  EXPECT_FALSE(sink.has_child("snapshot_0"));
  EXPECT_FALSE(sink.has_child("strong"));
  EXPECT_EQ(sink.child("sliding").dataset("edges").values.at(0), 0.0);  // no contact slides
}

}  // namespace
}  // namespace thicket::observers
