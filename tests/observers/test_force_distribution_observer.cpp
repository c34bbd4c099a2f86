// ForceDistributionObserver on hand-made contact lists whose histograms are worked out by hand.
#include "thicket/observers/force_distribution_observer.hpp"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/memory_sink.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/observers/builtin_observers.hpp"
#include "thicket/physics/components.hpp"

namespace thicket::observers {
namespace {

// Relative tolerance for densities computed through a few divisions (a few ulps).
constexpr double tight = 1e-14;

Settings observer_settings(const std::string& yaml) {
  return SettingsBuilder("test", ".").build(YAML::Load(yaml), *ForceDistributionObserver::info().schema);
}

ContactRecord contact(double normal_contact, double normal_lubrication = 0.0, Vec3 tangential = Vec3::Zero(),
                      ContactState state = ContactState::frictionless) {
  return ContactRecord{.normal_contact = normal_contact,
                       .normal_lubrication = normal_lubrication,
                       .tangential = tangential,
                       .state = state};
}

// A run whose contacts have friction (mu = 0.5): the tangential datasets exist.
RunInfo frictional_run() {
  RunInfo run;
  run.model.friction = FrictionLaw{.friction = 0.5};
  run.model.force_terms = {"contact"};
  return run;
}

// Feeds snapshots of the given contact lists through one observer, begin to end.
struct ObservedRun {
  MemorySink sink;
  Summary summary;

  ObservedRun(const std::string& params, const std::vector<std::vector<ContactRecord>>& snapshots,
              const RunInfo& run = frictional_run(), const std::vector<ContactRecord>& near_contacts = {}) {
    ForceDistributionObserver observer(observer_settings(params));
    observer.begin_run(run, sink);
    for (const auto& contacts : snapshots) {
      SnapshotView view;
      view.set_contacts(contacts);
      view.set_near_contacts(near_contacts);
      observer.observe(view, sink);
    }
    observer.end_run(sink, summary, "force_distribution");
  }
  [[nodiscard]] const std::vector<double>& values(const std::string& name) const { return sink.dataset(name).values; }
  [[nodiscard]] double attribute(const std::string& name) const { return std::get<double>(sink.attribute(name)); }
};

void expect_all_near(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_NEAR(actual[k], expected[k], tight * std::max(1.0, std::abs(expected[k]))) << "bin " << k;
  }
}

double integral(const std::vector<double>& edges, const std::vector<double>& density) {
  double sum = 0.0;
  for (std::size_t b = 0; b < density.size(); ++b) sum += density[b] * (edges[b + 1] - edges[b]);
  return sum;
}

TEST(ForceDistributionObserver, OneSnapshotGivesTheHandCountedHistogram) {
  // F_n = 1, 2, 3, 6 (total = contact + lubrication): <F_n> = 3, theta = 1/3, 2/3, 1, 2.
  // Bins of width 0.5 on [0, 2): one contact in each of the first three bins, theta = 2 is on
  // the upper edge and overflows. Density = 1 / (4 contacts * 0.5).
  const std::vector<ContactRecord> contacts{contact(0.5, 0.5), contact(2.0), contact(2.0, 1.0), contact(6.0)};
  const ObservedRun run("{bins: 4, theta_max: 2}", {contacts});
  expect_all_near(run.values("bin_edges"), {0.0, 0.5, 1.0, 1.5, 2.0});
  expect_all_near(run.values("pdf"), {0.5, 0.5, 0.5, 0.0});
  EXPECT_EQ(run.sink.dataset("pdf").shape, (std::vector<std::size_t>{1, 4}));
  EXPECT_DOUBLE_EQ(run.values("outside_fraction").at(0), 0.25);
  EXPECT_DOUBLE_EQ(run.values("underflow_fraction").at(0), 0.0);
  // The density integrates to 1 minus the outside fraction.
  EXPECT_NEAR(integral(run.values("bin_edges"), run.values("pdf")), 1.0 - 0.25, tight);
  EXPECT_DOUBLE_EQ(run.values("mean_normal_force").at(0), 3.0);
  // <theta^2> = (1/9 + 4/9 + 1 + 4) / 4 = 25/18.
  EXPECT_NEAR(run.values("theta_second_moment").at(0), 25.0 / 18.0, tight);
  EXPECT_DOUBLE_EQ(run.values("contacts").at(0), 4.0);
  const auto& mean = std::get<Summary::Mean>(run.summary.entries().at("force_distribution.mean_normal_force"));
  EXPECT_DOUBLE_EQ(mean.mean, 3.0);
  EXPECT_EQ(mean.samples, 1);
}

TEST(ForceDistributionObserver, RunNormalisedThetaDividesByTheMeanOverEverySnapshot) {
  // Snapshot A: F_n = 1, 1, 2 (its own mean 4/3); B: 2, 4 (mean 3). Over the run <F_n> = 10/5 = 2,
  // so theta_run is 0.5, 0.5, 1 in A and 1, 2 in B. Bins of width 1 on [0, 4): A's density is
  // 2/3, 1/3, 0, 0 and B's 0, 1/2, 1/2, 0; their mean 1/3, 5/12, 1/4, 0. <theta_run^2> over the
  // five contacts: (0.25 + 0.25 + 1 + 1 + 4)/5 = 1.3. Per snapshot (pdf_mean) A has theta =
  // 0.75, 0.75, 1.5 and B 2/3, 4/3: different.
  const std::vector<std::vector<ContactRecord>> snapshots{{contact(1.0), contact(1.0), contact(2.0)},
                                                           {contact(2.0), contact(4.0)}};
  const ObservedRun run("{bins: 4, theta_max: 4, run_normalised: true}", snapshots);
  expect_all_near(run.values("pdf_run_mean"), {1.0 / 3.0, 5.0 / 12.0, 0.25, 0.0});
  EXPECT_DOUBLE_EQ(run.attribute("mean_normal_force_run"), 2.0);
  EXPECT_NEAR(run.attribute("theta_second_moment_run"), 1.3, tight);
  EXPECT_NEAR(std::get<double>(run.summary.entries().at("force_distribution.theta_second_moment_run")), 1.3, tight);
  expect_all_near(run.values("pdf_mean"), {(2.0 / 3.0 + 0.5) / 2.0, (1.0 / 3.0 + 0.5) / 2.0, 0.0, 0.0});
  // The spread over snapshots, ddof = 1: bin 0 holds 2/3 and 0, so its std is (2/3)/sqrt(2).
  EXPECT_NEAR(run.values("pdf_run_std").at(0), (2.0 / 3.0) / std::sqrt(2.0), tight);
  // Off by default: nothing kept, nothing written.
  const ObservedRun plain("{bins: 4, theta_max: 4}", snapshots);
  EXPECT_FALSE(plain.sink.has_dataset("pdf_run_mean"));
}

TEST(ForceDistributionObserver, PairsWithinGapMinAddTheNearContactsWithTheirLubricationForce) {
  // Contacts F_n = 2, 4; near contacts (lubrication only) 0 and 2: with pairs: within_gap_min,
  // <F_n> = 2 and theta = 1, 2, 0, 1 in bins of width 1 on [0, 4): 1/4, 1/2, 1/4, 0. Without,
  // only the contacts: <F_n> = 3, theta = 2/3, 4/3.
  const std::vector<ContactRecord> contacts{contact(2.0), contact(4.0)};
  const std::vector<ContactRecord> near{contact(0.0, 0.0), contact(0.0, 2.0)};
  const ObservedRun with("{bins: 4, theta_max: 4, pairs: within_gap_min}", {contacts}, frictional_run(), near);
  expect_all_near(with.values("pdf"), {0.25, 0.5, 0.25, 0.0});
  EXPECT_DOUBLE_EQ(with.values("contacts").at(0), 4.0);
  EXPECT_DOUBLE_EQ(with.values("mean_normal_force").at(0), 2.0);
  const ObservedRun without("{bins: 4, theta_max: 4}", {contacts}, frictional_run(), near);
  expect_all_near(without.values("pdf"), {0.5, 0.5, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(without.values("contacts").at(0), 2.0);
}

TEST(ForceDistributionObserver, HistogramMomentsOfThetaAtBinCentresAreExact) {
  // theta at the centres 0.25, 0.75, 1.25, 1.75 of bins of width 0.5: <F_n> = 1, so mean theta
  // is 1 and the midpoint rule is exact: first moment 1, second (0.0625 + 0.5625 + 1.5625 + 3.0625)/4.
  const std::vector<ContactRecord> contacts{contact(0.25), contact(0.75), contact(1.25), contact(1.75)};
  const ObservedRun run("{bins: 4, theta_max: 2}", {contacts});
  EXPECT_NEAR(run.attribute("pdf_mean_integral"), 1.0, tight);
  EXPECT_NEAR(run.attribute("theta_mean_from_histogram"), 1.0, tight);
  EXPECT_NEAR(run.attribute("theta_second_moment_from_histogram"), 5.25 / 4.0, tight);
  EXPECT_NEAR(run.values("theta_second_moment").at(0), 5.25 / 4.0, tight);
}

TEST(ForceDistributionObserver, NegativeTotalForceIsUnderflowAndContactOptionIgnoresLubrication) {
  // Total forces 3, -1 (a pulling lubrication force), 2: <F_n> = 4/3, theta = 9/4, -3/4, 3/2.
  const std::vector<ContactRecord> contacts{contact(3.0), contact(0.5, -1.5), contact(1.5, 0.5)};
  const ObservedRun total("{bins: 3, theta_max: 3}", {contacts});
  // Bins of width 1: theta = 3/2 in [1, 2), 9/4 in [2, 3), -3/4 below 0. Density 1/(3 * 1).
  expect_all_near(total.values("pdf"), {0.0, 1.0 / 3.0, 1.0 / 3.0});
  EXPECT_NEAR(total.values("outside_fraction").at(0), 1.0 / 3.0, tight);
  EXPECT_NEAR(total.values("underflow_fraction").at(0), 1.0 / 3.0, tight);
  EXPECT_NEAR(total.values("mean_normal_force").at(0), 4.0 / 3.0, tight);

  // Contact forces only: 3, 0.5, 1.5, <F^C_n> = 5/3, theta = 9/5, 3/10, 9/10.
  const ObservedRun contact_only("{bins: 3, theta_max: 3, normal_force: contact}", {contacts});
  expect_all_near(contact_only.values("pdf"), {2.0 / 3.0, 1.0 / 3.0, 0.0});
  EXPECT_DOUBLE_EQ(contact_only.values("outside_fraction").at(0), 0.0);
  EXPECT_NEAR(contact_only.values("mean_normal_force").at(0), 5.0 / 3.0, tight);
  EXPECT_EQ(std::get<std::string>(contact_only.sink.attribute("normal_force")), "contact");
}

TEST(ForceDistributionObserver, MeanAndSampleStandardDeviationOverSnapshots) {
  // Snapshot A: F = 1, 3 -> theta = 1/2, 3/2 -> bins [0,1), [1,2) of width 1 hold 1 and 1: density 1/2, 1/2.
  // Snapshot B: F = 1, 1, 4 -> <F> = 2, theta = 1/2, 1/2, 2 -> 2 in [0,1), 1 in [2,3): 2/3, 0, 1/3.
  const std::vector<ContactRecord> a{contact(1.0), contact(3.0)};
  const std::vector<ContactRecord> b{contact(1.0), contact(1.0), contact(4.0)};
  const ObservedRun run("{bins: 3, theta_max: 3}", {a, b});
  const std::vector<double> density_a{0.5, 0.5, 0.0};
  const std::vector<double> density_b{2.0 / 3.0, 0.0, 1.0 / 3.0};
  std::vector<double> mean(3);
  std::vector<double> deviation(3);
  for (std::size_t k = 0; k < 3; ++k) {
    mean[k] = 0.5 * (density_a[k] + density_b[k]);
    // Sample standard deviation (ddof = 1) of two values: |x_a - x_b| / sqrt(2).
    deviation[k] = std::abs(density_a[k] - density_b[k]) / std::sqrt(2.0);
  }
  expect_all_near(run.values("pdf"), {0.5, 0.5, 0.0, 2.0 / 3.0, 0.0, 1.0 / 3.0});
  expect_all_near(run.values("pdf_mean"), mean);
  expect_all_near(run.values("pdf_std"), deviation);
  EXPECT_EQ(std::get<std::int64_t>(run.sink.attribute("snapshots")), 2);
  EXPECT_EQ(std::get<std::int64_t>(run.sink.attribute("std_ddof")), 1);
  const auto& force = std::get<Summary::Mean>(run.summary.entries().at("force_distribution.mean_normal_force"));
  EXPECT_DOUBLE_EQ(force.mean, 0.5 * (2.0 + 2.0));
  const auto& contacts = std::get<Summary::Mean>(run.summary.entries().at("force_distribution.contacts"));
  EXPECT_DOUBLE_EQ(contacts.mean, 2.5);
}

TEST(ForceDistributionObserver, StateSplitIsNormalisedByTheMeanOverAllContacts) {
  // F = 1 (frictionless), 2 and 4 (sticking), 5 (sliding): <F> = 3, theta = 1/3, 2/3, 4/3, 5/3.
  // Bins of width 0.5 on [0, 2). Each state's density is over its own contacts.
  const Vec3 none = Vec3::Zero();
  const std::vector<ContactRecord> contacts{contact(1.0, 0.0, none, ContactState::frictionless),
                                            contact(2.0, 0.0, none, ContactState::sticking),
                                            contact(4.0, 0.0, none, ContactState::sticking),
                                            contact(5.0, 0.0, none, ContactState::sliding)};
  const ObservedRun run("{bins: 4, theta_max: 2}", {contacts});
  expect_all_near(run.values("pdf_mean_frictionless"), {2.0, 0.0, 0.0, 0.0});  // 1 / (1 * 0.5)
  expect_all_near(run.values("pdf_mean_sticking"), {0.0, 1.0, 1.0, 0.0});      // 1 / (2 * 0.5)
  expect_all_near(run.values("pdf_mean_sliding"), {0.0, 0.0, 0.0, 2.0});
  EXPECT_DOUBLE_EQ(run.values("fraction_frictionless").at(0), 0.25);
  EXPECT_DOUBLE_EQ(run.values("fraction_sticking").at(0), 0.5);
  EXPECT_DOUBLE_EQ(run.values("fraction_sliding").at(0), 0.25);
  // Weighted by the state fractions the parts add up to the whole density.
  const std::vector<double>& whole = run.values("pdf_mean");
  for (std::size_t k = 0; k < whole.size(); ++k) {
    EXPECT_NEAR(0.25 * run.values("pdf_mean_frictionless")[k] + 0.5 * run.values("pdf_mean_sticking")[k] +
                    0.25 * run.values("pdf_mean_sliding")[k],
                whole[k], tight);
  }
}

TEST(ForceDistributionObserver, AStateAbsentFromASnapshotIsAveragedOverTheOthersOnly) {
  const Vec3 none = Vec3::Zero();
  // A: one sliding contact at theta = 1/2 (F = 1, with a frictionless one at F = 3, theta 3/2).
  // B: no sliding contact.
  const std::vector<ContactRecord> a{contact(1.0, 0.0, none, ContactState::sliding), contact(3.0)};
  const std::vector<ContactRecord> b{contact(1.0), contact(1.0)};
  const ObservedRun run("{bins: 2, theta_max: 2}", {a, b});
  expect_all_near(run.values("pdf_mean_sliding"), {1.0, 0.0});
  EXPECT_EQ(std::get<std::int64_t>(run.sink.attribute("snapshots_sliding")), 1);
  EXPECT_EQ(std::get<std::int64_t>(run.sink.attribute("snapshots_frictionless")), 2);
  EXPECT_FALSE(run.sink.has_dataset("pdf_mean_sticking"));
  EXPECT_DOUBLE_EQ(run.values("fraction_sliding").at(1), 0.0);
}

TEST(ForceDistributionObserver, TangentialDistributionOfTheFrictionalSnapshotsOnly) {
  // A: |F_t| = 5 (3-4-0), 1, 0 -> <|F_t|> = 2, ratios 5/2, 1/2, 0 -> bins of width 1 on [0, 3): 2, 0, 1.
  // B: no friction anywhere, <|F_t|> = 0: a NaN row, not averaged.
  const std::vector<ContactRecord> a{contact(1.0, 0.0, Vec3(3.0, 4.0, 0.0)), contact(1.0, 0.0, Vec3(0.0, 0.0, -1.0)),
                                     contact(1.0)};
  const std::vector<ContactRecord> b{contact(1.0)};
  const ObservedRun run("{bins: 3, theta_max: 3}", {a, b});
  expect_all_near(run.values("tangential_bin_edges"), {0.0, 1.0, 2.0, 3.0});
  expect_all_near(run.values("tangential_pdf_mean"), {2.0 / 3.0, 0.0, 1.0 / 3.0});
  EXPECT_TRUE(std::isnan(run.values("tangential_pdf_std").at(0)));  // one snapshot: no spread
  EXPECT_EQ(run.sink.dataset("tangential_pdf").shape, (std::vector<std::size_t>{2, 3}));
  EXPECT_TRUE(std::isnan(run.values("tangential_pdf").at(3)));
  EXPECT_EQ(std::get<std::int64_t>(run.sink.attribute("tangential_snapshots")), 1);
  EXPECT_DOUBLE_EQ(run.values("mean_tangential_force").at(0), 2.0);
  EXPECT_DOUBLE_EQ(run.values("mean_tangential_force").at(1), 0.0);
}

TEST(ForceDistributionObserver, AFrictionlessSceneWritesNoTangentialDatasets) {
  // The model says so (the contact term's law with mu = 0), as a scene with forces.contact: {} makes it.
  Registry registry;
  physics::register_components(registry);
  register_builtin_observers(registry);
  const Settings scene = SettingsBuilder("scene.yaml", ".").build(
      YAML::Load("{run: {steps: 1}, particles: {count: 10}, volume_fraction: 0.1, forces: {contact: {}}}"),
      scene_schema(registry));
  RunInfo info;
  info.model = registry.make_physics(scene)->model();
  ASSERT_TRUE(info.model.friction);
  EXPECT_FALSE(info.model.friction->frictional());
  RunInfo without_contacts;  // no term owns contacts (a model of drag alone)
  without_contacts.model.force_terms = {"drag"};
  for (const RunInfo& run_info : {info, without_contacts}) {
    const ObservedRun run("{bins: 2, theta_max: 2}", {{contact(1.0)}}, run_info);
    EXPECT_TRUE(run.sink.has_dataset("pdf_mean"));
    EXPECT_FALSE(run.sink.has_dataset("tangential_pdf"));
    EXPECT_FALSE(run.sink.has_dataset("tangential_pdf_mean"));
    EXPECT_FALSE(run.sink.has_dataset("tangential_bin_edges"));
  }
}

TEST(ForceDistributionObserver, ASnapshotWithoutContactsRecordsZeroContactsAndIsNotAveraged) {
  const std::vector<ContactRecord> a{contact(1.0), contact(3.0)};  // density 1/2, 1/2 on [0,1), [1,2)
  const ObservedRun run("{bins: 2, theta_max: 2}", {a, {}});
  expect_all_near(run.values("contacts"), {2.0, 0.0});
  EXPECT_EQ(run.sink.dataset("pdf").shape, (std::vector<std::size_t>{2, 2}));
  EXPECT_TRUE(std::isnan(run.values("pdf").at(2)));
  EXPECT_TRUE(std::isnan(run.values("mean_normal_force").at(1)));
  EXPECT_TRUE(std::isnan(run.values("fraction_frictionless").at(1)));
  expect_all_near(run.values("pdf_mean"), {0.5, 0.5});
  EXPECT_EQ(std::get<std::int64_t>(run.sink.attribute("snapshots")), 1);
  // The NaN stays out of the steady mean; the zero count does not.
  const auto& force = std::get<Summary::Mean>(run.summary.entries().at("force_distribution.mean_normal_force"));
  EXPECT_DOUBLE_EQ(force.mean, 2.0);
  EXPECT_EQ(force.samples, 1);
  EXPECT_DOUBLE_EQ(std::get<Summary::Mean>(run.summary.entries().at("force_distribution.contacts")).mean, 1.0);
}

TEST(ForceDistributionObserver, LogarithmicBins) {
  // Edges 0.1, 1, 10. F = 1, 1, 2, -0.5 (total): <F> = 7/8, theta = 8/7, 8/7, 16/7, -4/7.
  // Three in [1, 10), none in [0.1, 1), theta <= 0 is underflow. Density 3/(4 * 9).
  const std::vector<ContactRecord> contacts{contact(1.0), contact(1.0), contact(2.0), contact(0.5, -1.0)};
  const ObservedRun run("{bins: 2, theta_max: 10, log_bins: true, theta_min: 0.1}", {contacts});
  expect_all_near(run.values("bin_edges"), {0.1, 1.0, 10.0});
  expect_all_near(run.values("pdf"), {0.0, 3.0 / 36.0});
  EXPECT_DOUBLE_EQ(run.values("underflow_fraction").at(0), 0.25);
  EXPECT_NEAR(integral(run.values("bin_edges"), run.values("pdf")), 1.0 - 0.25, tight);
}

TEST(ForceDistributionObserver, BinningCombinationsAreConfigErrors) {
  EXPECT_THROW((void)ForceDistributionObserver(observer_settings("{theta_min: 0.1}")), ConfigError);
  EXPECT_THROW((void)ForceDistributionObserver(observer_settings("{log_bins: true, theta_min: 6}")), ConfigError);
  EXPECT_THROW((void)observer_settings("{bins: 0}"), ConfigError);
  EXPECT_THROW((void)observer_settings("{normal_force: lubrication}"), ConfigError);
  EXPECT_NO_THROW((void)ForceDistributionObserver(observer_settings("{log_bins: true}")));
}

}  // namespace
}  // namespace thicket::observers
