// MobilizationObserver: contacts placed at, below and above the Coulomb cap by hand, and the
// same counts on a real frictional shear run against the physics' own state flags.
#include "thicket/observers/mobilization_observer.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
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

// A contact with load |F^C_n| = load and a tangential force of magnitude |F_t| = tangential.
ContactRecord contact(double load, double tangential, ContactState state = ContactState::sticking) {
  return ContactRecord{.normal_contact = load, .tangential = Vec3(0.0, tangential, 0.0), .state = state};
}

class MobilizationScene : public ::testing::Test {
 protected:
  MobilizationScene() {
    physics::register_components(registry_);
    register_builtin_observers(registry_);
  }

  // Validated and checked, as load_scene does it.
  Settings scene(const std::string& yaml) const {
    Settings settings = SettingsBuilder("scene.yaml", ::testing::TempDir()).build(YAML::Load(yaml), scene_schema(registry_));
    registry_.check_scene(settings);
    return settings;
  }

  // The model a scene with these contact keys gives (the physics', built from the scene).
  ModelView model(const std::string& contact_keys) const {
    return registry_.make_physics(scene(base_ + "forces: {contact: " + contact_keys + "}\n"))->model();
  }

  // The observer's series after one snapshot of `contacts` in a scene with these contact keys.
  MemorySink observe(const std::string& contact_keys, const std::vector<ContactRecord>& contacts,
                     const std::string& params = "{}") const {
    MobilizationObserver observer(
        SettingsBuilder("test", ".").build(YAML::Load(params), *MobilizationObserver::info().schema));
    RunInfo info;
    info.model = model(contact_keys);
    MemorySink sink;
    observer.begin_run(info, sink);
    SnapshotView view;
    view.set_particles(ids_, radii_, species_);
    view.set_contacts(contacts);
    observer.observe(view, sink);
    return sink;
  }

  static double value(const MemorySink& sink, const std::string& name) { return sink.dataset(name).values.at(0); }

  Registry registry_;
  const std::string base_ = "run: {steps: 1}\nparticles: {count: 10}\nvolume_fraction: 0.1\n";
  const std::vector<std::uint64_t> ids_{0, 1, 2};
  const std::vector<double> radii_{0.7, 0.5, 0.7};
  const std::vector<std::uint8_t> species_{1, 0, 1};
};

TEST(CountMobilization, AtJustBelowAndAboveTheFullCap) {
  // mu = 0.5, load 2: cap 1. At the cap and above it count, 1 - 1e-3 below does not at the
  // default tolerance, but does at tolerance 1e-2.
  const FrictionLaw limit{.friction = 0.5};
  const std::vector<ContactRecord> contacts{contact(2.0, 1.0), contact(2.0, 1.0 - 1e-3), contact(2.0, 1.0 + 1e-3)};
  const MobilizationCounts strict = count_mobilization(contacts, limit, 1e-6);
  EXPECT_EQ(strict.contacts, 3u);
  EXPECT_EQ(strict.frictional, 3u);
  EXPECT_EQ(strict.mobilized, 2u);
  EXPECT_EQ(count_mobilization(contacts, limit, 1e-2).mobilized, 3u);
  EXPECT_EQ(count_mobilization(contacts, limit, 0.0).mobilized, 2u);  // exactly at the cap is mobilized
}

TEST(CountMobilization, TheReducedCapSubtractsTheCriticalLoad) {
  // mu = 0.5, F_CLM = 1, load 3: the reduced cap is 0.5 (3 - 1) = 1, the full cap 1.5.
  const std::vector<ContactRecord> contacts{contact(3.0, 1.0), contact(3.0, 1.5), contact(3.0, 0.9)};
  const FrictionLaw reduced{.friction = 0.5, .critical_load = 1.0, .cap = FrictionCap::reduced};
  const FrictionLaw full{.friction = 0.5, .critical_load = 1.0, .cap = FrictionCap::full};
  EXPECT_EQ(count_mobilization(contacts, reduced, 1e-6).mobilized, 2u);  // 1.0 and 1.5 reach 1
  EXPECT_EQ(count_mobilization(contacts, full, 1e-6).mobilized, 1u);     // only 1.5 reaches 1.5
  EXPECT_EQ(count_mobilization(contacts, full, 1e-6).frictional, 3u);
}

TEST(CountMobilization, FrictionActsOnlyAboveTheCriticalLoad) {
  // F_CLM = 1: loads 0.5 and exactly 1 are frictionless (|F_n| > F_CLM is strict); 1.5 and a
  // dashpot-dominated contact with F^C_n = -2 (|F_n| = 2) have friction. F_t = 0 below the
  // threshold, as the physics sets it, and that zero is not "at the cap".
  const FrictionLaw limit{.friction = 0.5, .critical_load = 1.0};
  const std::vector<ContactRecord> contacts{contact(0.5, 0.0, ContactState::frictionless),
                                            contact(1.0, 0.0, ContactState::frictionless),
                                            contact(1.5, 0.75, ContactState::sliding),
                                            contact(-2.0, 0.1, ContactState::sticking)};
  const MobilizationCounts counts = count_mobilization(contacts, limit, 1e-6);
  EXPECT_EQ(counts.frictional, 2u);
  EXPECT_EQ(counts.mobilized, 1u);
  EXPECT_EQ(counts.sliding, 1u);
  EXPECT_EQ(counts.sticking, 1u);
}

TEST(CountMobilization, HugeFrictionMobilizesNothingAndNoFrictionHasNoFrictionalContacts) {
  const std::vector<ContactRecord> contacts{contact(1.0, 0.3), contact(2.0, 5.0)};
  const MobilizationCounts huge = count_mobilization(contacts, FrictionLaw{.friction = 1e12}, 1e-6);
  EXPECT_EQ(huge.frictional, 2u);
  EXPECT_EQ(huge.mobilized, 0u);
  // mu = 0: the cap is 0 and F_t = 0, but a contact without friction is never mobilized.
  const std::vector<ContactRecord> dry{contact(1.0, 0.0, ContactState::frictionless)};
  const MobilizationCounts none = count_mobilization(dry, FrictionLaw{}, 1e-6);
  EXPECT_EQ(none.frictional, 0u);
  EXPECT_EQ(none.mobilized, 0u);
}

TEST_F(MobilizationScene, RecordsTheFractionsAndTheOnsetStress) {
  // mu = 0.5, F_CLM = 1, reduced cap. Loads 0.5 (frictionless), 3 at cap 1 (sliding),
  // 3 below (sticking), 2 at cap 0.5 but flagged sticking (exactly on the cone).
  const std::vector<ContactRecord> contacts{contact(0.5, 0.0, ContactState::frictionless),
                                            contact(3.0, 1.0, ContactState::sliding),
                                            contact(3.0, 0.2, ContactState::sticking),
                                            contact(2.0, 0.5, ContactState::sticking)};
  const MemorySink sink = observe("{friction: 0.5, critical_load: 1, cap: reduced}", contacts);
  EXPECT_DOUBLE_EQ(value(sink, "contacts"), 4.0);
  EXPECT_DOUBLE_EQ(value(sink, "frictional_fraction"), 0.75);
  EXPECT_DOUBLE_EQ(value(sink, "mobilized_fraction"), 0.5);
  EXPECT_DOUBLE_EQ(value(sink, "sliding_fraction"), 0.25);
  EXPECT_DOUBLE_EQ(value(sink, "sticking_fraction"), 0.5);
  // sigma* = F_CLM / (1.5 pi d_s^2), d_s = 2 * 0.5 = 1.
  EXPECT_DOUBLE_EQ(std::get<double>(sink.attribute("smallest_diameter")), 1.0);
  EXPECT_DOUBLE_EQ(std::get<double>(sink.attribute("onset_stress")), 1.0 / (1.5 * std::numbers::pi));
  EXPECT_EQ(std::get<std::string>(sink.attribute("cap")), "reduced");
  EXPECT_DOUBLE_EQ(std::get<double>(sink.attribute("friction")), 0.5);
  EXPECT_DOUBLE_EQ(std::get<double>(sink.attribute("critical_load")), 1.0);

  // The full caps mu |F_n| = 1.5 (load 3) and 1 (load 2) are reached by no contact.
  const MemorySink full = observe("{friction: 0.5, critical_load: 1}", contacts);
  EXPECT_DOUBLE_EQ(value(full, "mobilized_fraction"), 0.0);
  // Without a critical load there is no onset stress.
  const MemorySink plain = observe("{friction: 0.5}", contacts);
  EXPECT_THROW((void)plain.attribute("onset_stress"), std::out_of_range);
}

TEST_F(MobilizationScene, SummaryHasTheSteadyMeans) {
  MobilizationObserver observer(SettingsBuilder("test", ".").build(YAML::Load("{}"), *MobilizationObserver::info().schema));
  RunInfo info;
  info.model = model("{friction: 0.5}");
  MemorySink sink;
  observer.begin_run(info, sink);
  // Load 2, cap 1: snapshot A half mobilized, snapshot B none, snapshot C no contacts (NaN, left out).
  const std::vector<ContactRecord> a{contact(2.0, 1.0), contact(2.0, 0.5)};
  const std::vector<ContactRecord> b{contact(2.0, 0.5)};
  const std::vector<ContactRecord> none;
  for (const auto* contacts : {&a, &b, &none}) {
    SnapshotView view;
    view.set_contacts(*contacts);
    observer.observe(view, sink);
  }
  EXPECT_TRUE(std::isnan(sink.dataset("mobilized_fraction").values.at(2)));
  Summary summary;
  observer.end_run(sink, summary, "mobilization");
  const auto& mobilized = std::get<Summary::Mean>(summary.entries().at("mobilization.mobilized_fraction"));
  EXPECT_DOUBLE_EQ(mobilized.mean, 0.25);
  EXPECT_EQ(mobilized.samples, 2);
  EXPECT_DOUBLE_EQ(std::get<Summary::Mean>(summary.entries().at("mobilization.frictional_fraction")).mean, 1.0);
  EXPECT_EQ(summary.entries().count("mobilization.sliding_fraction"), 1u);
}

TEST_F(MobilizationScene, ASceneWithoutContactsIsRefused) {
  try {
    (void)scene(base_ + "forces: {drag: {}}\nobservers: [{type: coordination, every: {steps: 1}}, {type: mobilization, every: {steps: 1}}]\n");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& error) {
    // The registry's check of the observer's requires_force_terms, not the observer reading force keys.
    EXPECT_EQ(error.key_path(), "observers[1].type");
    EXPECT_EQ(error.expected(), "a scene with forces.contact (a mobilization observer reads the contact term)");
    EXPECT_EQ(error.got(), "no forces.contact");
  }
  EXPECT_NO_THROW((void)scene(base_ + "forces: {contact: {}}\nobservers: [{type: mobilization, every: {steps: 1}}]\n"));
  // Without the scene check (a caller that skipped it), begin_run refuses a model without contacts as well.
  const Settings settings = SettingsBuilder("scene.yaml", ".").build(YAML::Load(base_ + "forces: {drag: {}}\n"),
                                                                     scene_schema(registry_));
  MobilizationObserver observer(SettingsBuilder("test", ".").build(YAML::Load("{}"), *MobilizationObserver::info().schema));
  RunInfo info;
  info.model = registry_.make_physics(settings)->model();
  EXPECT_FALSE(info.model.friction);
  MemorySink sink;
  EXPECT_THROW(observer.begin_run(info, sink), std::runtime_error);
}

TEST_F(MobilizationScene, AgreesWithThePhysicsStateFlagsInAShearedFrictionalPacking) {
  // Independent cross-check on real forces: the contact term decides sliding with its own
  // Coulomb rule, the observer from the recorded forces. Every sliding contact sits on the cap
  // (to the rounding the tolerance absorbs), and friction is active exactly on the contacts
  // the physics flags sticking or sliding. Both caps, with a critical load that splits the
  // contacts into frictionless and frictional ones.
  for (const std::string cap : {"full", "reduced"}) {
    const Settings settings = scene(
        "seed: 4\nrun: {steps: 1}\nparticles: {count: 100}\nvolume_fraction: 0.56\n"
        "flow: {shear_rate: 1.0, stokes_number: 0.1}\n"
        "forces: {contact: {stiffness: 1.0e4, friction: 0.5, critical_load: 5, cap: " + cap + "}, drag: {}}\n");
    const auto physics = registry_.make_physics(settings);
    // The law the physics says it applies (the one the observer gets), and it is the scene's.
    ASSERT_TRUE(physics->model().friction) << cap;
    const FrictionLaw limit = *physics->model().friction;
    EXPECT_EQ(limit.friction, 0.5);
    EXPECT_EQ(limit.critical_load, 5.0);
    EXPECT_EQ(friction_cap_name(limit.cap), cap);
    MobilizationCounts total;
    for (int snapshot = 0; snapshot < 3; ++snapshot) {
      physics->advance(300);
      const SnapshotView& view = physics->snapshot(Need::contacts);
      EXPECT_EQ(&view.model(), &physics->model());
      const MobilizationCounts counts = count_mobilization(view.contacts(), limit, 1e-6);
      EXPECT_EQ(counts.frictional, counts.sticking + counts.sliding) << cap;
      EXPECT_GE(counts.mobilized, counts.sliding) << cap;
      total.contacts += counts.contacts;
      total.frictional += counts.frictional;
      total.sliding += counts.sliding;
      total.mobilized += counts.mobilized;
    }
    // The scene must exercise all three kinds, or the test proves nothing.
    EXPECT_GT(total.sliding, 0u) << cap;
    EXPECT_GT(total.frictional, total.sliding) << cap;
    EXPECT_GT(total.contacts, total.frictional) << cap;
  }
}

TEST_F(MobilizationScene, ToleranceMustBeBelowOne) {
  const ComponentInfo info = MobilizationObserver::info();
  const ParameterSchema& schema = *info.schema;
  EXPECT_THROW((void)SettingsBuilder("test", ".").build(YAML::Load("{tolerance: 1}"), schema), ConfigError);
  EXPECT_THROW((void)SettingsBuilder("test", ".").build(YAML::Load("{tolerance: -0.1}"), schema), ConfigError);
  EXPECT_NO_THROW((void)SettingsBuilder("test", ".").build(YAML::Load("{tolerance: 0}"), schema));
}

}  // namespace
}  // namespace thicket::observers
