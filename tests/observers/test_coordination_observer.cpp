#include "thicket/observers/coordination_observer.hpp"

#include <gtest/gtest.h>

#include "thicket/framework/memory_sink.hpp"

namespace thicket::observers {
namespace {

std::vector<ContactRecord> pairs(std::initializer_list<std::pair<std::uint32_t, std::uint32_t>> list) {
  std::vector<ContactRecord> contacts;
  for (auto [i, j] : list) contacts.push_back(ContactRecord{.i = i, .j = j, .normal_contact = 1.0});
  return contacts;
}

TEST(CoordinationWithoutRattlers, AChainOfThreeIsAllRattlersAtThresholdTwo) {
  // 0-1-2: the ends have one contact and go first; then the middle has none left.
  const auto contacts = pairs({{0, 1}, {1, 2}});
  const auto backbone = coordination_without_rattlers(3, contacts, 2);
  EXPECT_EQ(backbone.particles, 0u);
  EXPECT_EQ(backbone.z, 0.0);
  // With threshold 1 nobody is a rattler: Z = 2 * 2 / 3.
  const auto all = coordination_without_rattlers(3, contacts, 1);
  EXPECT_EQ(all.particles, 3u);
  EXPECT_DOUBLE_EQ(all.z, 4.0 / 3.0);
}

TEST(CoordinationWithoutRattlers, ATetrahedronSurvivesItsDanglingNeighbour) {
  // A tetrahedron 0..3 (each grain 3 contacts), grain 4 touching grain 0 only, grain 5 alone.
  const auto contacts = pairs({{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {0, 4}});
  const auto backbone = coordination_without_rattlers(6, contacts, 3);
  EXPECT_EQ(backbone.particles, 4u);
  EXPECT_DOUBLE_EQ(backbone.z, 3.0);  // grain 0's contact with the removed grain 4 no longer counts
  EXPECT_EQ(coordination_without_rattlers(6, contacts, 4).particles, 0u);
}

TEST(CoordinationObserver, RecordsZAsTwiceTheContactsOverN) {
  auto schema = CoordinationObserver::info().schema;
  ASSERT_NE(schema, nullptr);
  const YAML::Node params = YAML::Load("{rattler_threshold: 2}");
  const Settings settings = SettingsBuilder("test", ".").build(params, *schema);
  CoordinationObserver observer(settings);

  const std::vector<std::uint64_t> ids{0, 1, 2, 3};
  const std::vector<double> radii(4, 0.5);
  const auto contacts = pairs({{0, 1}, {1, 2}, {2, 0}});  // a triangle and one rattler
  SnapshotView view;
  view.ids = ids;
  view.radii = radii;
  view.contacts = contacts;
  MemorySink sink;
  observer.observe(view, sink);
  EXPECT_DOUBLE_EQ(sink.dataset("Z").values.at(0), 2.0 * 3 / 4);
  EXPECT_DOUBLE_EQ(sink.dataset("Z_without_rattlers").values.at(0), 2.0);
  EXPECT_DOUBLE_EQ(sink.dataset("rattler_fraction").values.at(0), 0.25);

  Summary summary;
  observer.end_run(sink, summary, "coordination");
  const auto& mean = std::get<Summary::Mean>(summary.entries().at("coordination.Z"));
  EXPECT_DOUBLE_EQ(mean.mean, 1.5);
  EXPECT_EQ(mean.samples, 1);
}

}  // namespace
}  // namespace thicket::observers
