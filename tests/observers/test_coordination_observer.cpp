#include "thicket/observers/coordination_observer.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "thicket/framework/memory_sink.hpp"

namespace thicket::observers {
namespace {

std::vector<ContactRecord> pairs(std::initializer_list<std::pair<std::uint32_t, std::uint32_t>> list) {
  std::vector<ContactRecord> contacts;
  for (auto [i, j] : list) contacts.push_back(ContactRecord{.i = i, .j = j, .normal_contact = 1.0});
  return contacts;
}

CoordinationObserver make_observer(const std::string& yaml) {
  auto schema = CoordinationObserver::info().schema;
  const Settings settings = SettingsBuilder("test", ".").build(YAML::Load(yaml), *schema);
  return CoordinationObserver(settings);
}

const Summary::Mean& mean_of(const Summary& summary, const std::string& key) {
  return std::get<Summary::Mean>(summary.entries().at(key));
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

TEST(ContactNumberFractions, AChainOfThreeHasTwoEndsAndAMiddle) {
  // 0-1-2 plus a loose sphere 3: k = 0 once, k = 1 twice (the ends), k = 2 once (the middle).
  const auto f = contact_number_fractions(4, pairs({{0, 1}, {1, 2}}), 4);
  EXPECT_EQ(f, (std::vector<double>{0.25, 0.5, 0.25, 0.0, 0.0}));
  // The distribution's mean is Z = 2 N_c / N when nobody reaches the last bin.
  double mean = 0.0;
  for (std::size_t k = 0; k < f.size(); ++k) mean += static_cast<double>(k) * f[k];
  EXPECT_DOUBLE_EQ(mean, 2.0 * 2 / 4);
}

TEST(ContactNumberFractions, TheLastBinHoldsEveryoneAtOrAboveTheMaximum) {
  // A star: sphere 0 touches 1..5 (five contacts), the leaves one each. With K = 3 the centre
  // goes to the bin ">= 3"; with K = 5 it lands in bin 5 exactly.
  const auto star = pairs({{0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}});
  EXPECT_EQ(contact_number_fractions(6, star, 3), (std::vector<double>{0.0, 5.0 / 6.0, 0.0, 1.0 / 6.0}));
  const auto f = contact_number_fractions(6, star, 5);
  EXPECT_DOUBLE_EQ(f[1], 5.0 / 6.0);
  EXPECT_DOUBLE_EQ(f[5], 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(std::accumulate(f.begin(), f.end(), 0.0), 1.0);
}

// Five spheres, species [s, s, s, l, l], five contacts with known states:
//   (0,1) s-s frictionless, (0,3) s-l sticking, (1,3) s-l sliding, (2,4) s-l sticking, (3,4) l-l sliding.
// So N_ss = 1, N_sl = 3, N_ll = 1, N_s = 3, N_l = 2; frictionless 1, sticking 2, sliding 2.
std::vector<ContactRecord> mixed_contacts() {
  auto contacts = pairs({{0, 1}, {0, 3}, {1, 3}, {2, 4}, {3, 4}});
  const ContactState states[] = {ContactState::frictionless, ContactState::sticking, ContactState::sliding,
                                 ContactState::sticking, ContactState::sliding};
  for (std::size_t k = 0; k < contacts.size(); ++k) contacts[k].state = states[k];
  return contacts;
}
const std::vector<std::uint8_t> mixed_species{0, 0, 0, 1, 1};

TEST(CoordinationByState, CountsEachStateTwicePerParticle) {
  const auto z = coordination_by_state(5, mixed_contacts());
  EXPECT_DOUBLE_EQ(z[0], 2.0 * 1 / 5);
  EXPECT_DOUBLE_EQ(z[1], 2.0 * 2 / 5);
  EXPECT_DOUBLE_EQ(z[2], 2.0 * 2 / 5);
  EXPECT_DOUBLE_EQ(z[0] + z[1] + z[2], 2.0 * 5 / 5);
}

TEST(CoordinationBySpecies, CountsPartnersOfEachSpeciesPerParticleOfTheFirst) {
  const auto z = coordination_by_species(mixed_species, 2, mixed_contacts());
  ASSERT_EQ(z.z_pair.size(), 4u);
  EXPECT_DOUBLE_EQ(z.z_pair[0], 2.0 * 1 / 3);  // Z_ss = 2 N_ss / N_s
  EXPECT_DOUBLE_EQ(z.z_pair[1], 3.0 / 3);      // Z_sl = N_sl / N_s
  EXPECT_DOUBLE_EQ(z.z_pair[2], 3.0 / 2);      // Z_ls = N_sl / N_l
  EXPECT_DOUBLE_EQ(z.z_pair[3], 2.0 * 1 / 2);  // Z_ll = 2 N_ll / N_l
  EXPECT_DOUBLE_EQ(z.z_species[0], 5.0 / 3);   // sphere 0: 2, sphere 1: 2, sphere 2: 1
  EXPECT_DOUBLE_EQ(z.z_species[1], 5.0 / 2);   // sphere 3: 3, sphere 4: 2
  // The species' contact ends add up to all ends: N_s Z_s + N_l Z_l = 2 N_c.
  EXPECT_DOUBLE_EQ(3 * z.z_species[0] + 2 * z.z_species[1], 2.0 * 5);
}

TEST(CoordinationBySpecies, ASpeciesWithoutParticlesHasZeroZ) {
  const std::vector<std::uint8_t> species{0, 0, 2};
  const auto z = coordination_by_species(species, 3, pairs({{0, 1}, {1, 2}}));
  EXPECT_DOUBLE_EQ(z.z_pair[0 * 3 + 0], 1.0);  // 2 * 1 / 2
  EXPECT_DOUBLE_EQ(z.z_pair[0 * 3 + 2], 0.5);
  EXPECT_DOUBLE_EQ(z.z_pair[2 * 3 + 0], 1.0);
  EXPECT_EQ(z.z_species[1], 0.0);
}

TEST(CoordinationObserver, RecordsZAsTwiceTheContactsOverN) {
  CoordinationObserver observer = make_observer("{rattler_threshold: 2}");
  const std::vector<std::uint64_t> ids{0, 1, 2, 3};
  const std::vector<double> radii(4, 0.5);
  const std::vector<std::uint8_t> species(4, 0);
  const auto contacts = pairs({{0, 1}, {1, 2}, {2, 0}});  // a triangle and one rattler
  SnapshotView view;
  view.set_particles(ids, radii, species);
  view.set_contacts(contacts);
  view.set_near_contacts({});
  MemorySink sink;
  observer.observe(view, sink);
  EXPECT_DOUBLE_EQ(sink.dataset("Z").values.at(0), 2.0 * 3 / 4);
  EXPECT_DOUBLE_EQ(sink.dataset("Z_without_rattlers").values.at(0), 2.0);
  EXPECT_DOUBLE_EQ(sink.dataset("rattler_fraction").values.at(0), 0.25);
  // No near contacts in the view: Z_within_gap_min is Z.
  EXPECT_DOUBLE_EQ(sink.dataset("Z_within_gap_min").values.at(0), 1.5);
  // One species: Z_s0_s0 is Z.
  EXPECT_DOUBLE_EQ(sink.dataset("Z_s0_s0").values.at(0), 1.5);
  EXPECT_FALSE(sink.has_dataset("Z_s0_s1"));

  Summary summary;
  observer.end_run(sink, summary, "coordination");
  const auto& mean = mean_of(summary, "coordination.Z");
  EXPECT_DOUBLE_EQ(mean.mean, 1.5);
  EXPECT_EQ(mean.samples, 1);
}

TEST(CoordinationObserver, NearContactsCountOnlyInZWithinGapMin) {
  CoordinationObserver observer = make_observer("{}");
  EXPECT_TRUE(observer.needs().has(Need::near_contacts));
  const std::vector<std::uint64_t> ids{0, 1, 2, 3};
  const std::vector<double> radii(4, 0.5);
  const auto contacts = pairs({{0, 1}});
  const auto near = pairs({{1, 2}, {2, 3}});
  const std::vector<std::uint8_t> species(4, 0);
  SnapshotView view;
  view.set_particles(ids, radii, species);
  view.set_contacts(contacts);
  view.set_near_contacts(near);
  MemorySink sink;
  observer.observe(view, sink);
  EXPECT_DOUBLE_EQ(sink.dataset("Z").values.at(0), 0.5);
  EXPECT_DOUBLE_EQ(sink.dataset("Z_within_gap_min").values.at(0), 2.0 * 3 / 4);
}

TEST(CoordinationObserver, WritesStatesSpeciesPairsAndTheDistribution) {
  CoordinationObserver observer = make_observer("{max_contacts: 3}");
  const std::vector<std::uint64_t> ids{0, 1, 2, 3, 4};
  const std::vector<double> radii{0.5, 0.5, 0.5, 0.7, 0.7};
  const auto contacts = mixed_contacts();
  SnapshotView view;
  view.set_particles(ids, radii, mixed_species);
  view.set_contacts(contacts);
  view.set_near_contacts({});
  MemorySink sink;
  observer.begin_run(RunInfo{}, sink);
  EXPECT_EQ(sink.dataset("contact_number").shape, (std::vector<std::size_t>{4}));
  observer.observe(view, sink);
  const auto value = [&](const std::string& name) { return sink.dataset(name).values.at(0); };
  EXPECT_DOUBLE_EQ(value("Z_frictionless"), 0.4);
  EXPECT_DOUBLE_EQ(value("Z_sticking"), 0.8);
  EXPECT_DOUBLE_EQ(value("Z_sliding"), 0.8);
  EXPECT_DOUBLE_EQ(value("Z_s0_s0"), 2.0 / 3);
  EXPECT_DOUBLE_EQ(value("Z_s0_s1"), 1.0);
  EXPECT_DOUBLE_EQ(value("Z_s1_s0"), 1.5);
  EXPECT_DOUBLE_EQ(value("Z_s1_s1"), 1.0);
  EXPECT_DOUBLE_EQ(value("Z_s0"), 5.0 / 3);
  EXPECT_DOUBLE_EQ(value("Z_s1"), 2.5);
  // Contacts per sphere: 2, 2, 1, 3, 2 -> k = 1: 1/5, k = 2: 3/5, k >= 3: 1/5.
  const auto& f = sink.dataset("contact_number_fraction");
  EXPECT_EQ(f.shape, (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(f.values, (std::vector<double>{0.0, 0.2, 0.6, 0.2}));

  // A second snapshot without contacts: everyone in bin 0. The mean over both is the average.
  view.set_contacts({});
  observer.observe(view, sink);
  Summary summary;
  observer.end_run(sink, summary, "coordination");
  EXPECT_EQ(sink.dataset("contact_number_fraction").shape, (std::vector<std::size_t>{2, 4}));
  const auto& mean = sink.dataset("contact_number_fraction_mean");
  EXPECT_EQ(mean.shape, (std::vector<std::size_t>{4}));
  EXPECT_EQ(mean.values, (std::vector<double>{0.5, 0.1, 0.3, 0.1}));
  EXPECT_DOUBLE_EQ(mean_of(summary, "coordination.Z_s1_s0").mean, 0.75);
  EXPECT_DOUBLE_EQ(mean_of(summary, "coordination.Z_sliding").mean, 0.4);
}

TEST(CoordinationObserver, RefusesASnapshotWithAnotherNumberOfSpecies) {
  CoordinationObserver observer = make_observer("{}");
  const std::vector<std::uint64_t> ids{0, 1};
  const std::vector<double> radii{0.5, 0.7};
  const std::vector<std::uint8_t> two{0, 1};
  const std::vector<std::uint8_t> one{0, 0};
  SnapshotView view;
  view.set_particles(ids, radii, two);
  view.set_contacts({});
  view.set_near_contacts({});
  MemorySink sink;
  observer.observe(view, sink);
  view.set_particles(ids, radii, one);
  EXPECT_THROW(observer.observe(view, sink), std::logic_error);
}

}  // namespace
}  // namespace thicket::observers
