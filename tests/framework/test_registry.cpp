#include "thicket/framework/registry.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace thicket {
namespace {

class ThresholdObserver : public Observer {
 public:
  explicit ThresholdObserver(double threshold) : threshold_(threshold) {}
  [[nodiscard]] Needs needs() const override { return Need::contacts | Need::positions; }
  void observe(const SnapshotView& snapshot, Sink& sink) override { (void)snapshot; (void)sink; }
  [[nodiscard]] double threshold() const { return threshold_; }

 private:
  double threshold_;
};

class StillPhysics : public PhysicsModule {
 public:
  explicit StillPhysics(std::size_t particles) : particles_(particles) {}
  [[nodiscard]] const Clock& clock() const override { return clock_; }
  [[nodiscard]] double timestep() const override { return 1.0; }
  [[nodiscard]] double shear_rate() const override { return 0.0; }
  [[nodiscard]] std::size_t particle_count() const override { return particles_; }
  [[nodiscard]] const ModelView& model() const override { return model_; }
  std::int64_t advance(std::int64_t steps) override {
    clock_.step += steps;
    return steps;
  }
  [[nodiscard]] const SnapshotView& snapshot(Needs needs) override {
    (void)needs;
    return view_;
  }
  void write_state(Sink& group) const override { (void)group; }
  [[nodiscard]] std::vector<std::pair<std::string, std::string>> facts() const override { return {}; }

 private:
  std::size_t particles_;
  Clock clock_;
  ModelView model_;
  SnapshotView view_;
};

std::shared_ptr<const ParameterSchema> threshold_schema() {
  auto schema = std::make_shared<ParameterSchema>("coordination", "contacts per grain");
  ParameterSpec threshold;
  threshold.name = "threshold";
  threshold.type = ParameterType::real;
  threshold.doc = "force threshold";
  threshold.default_value = "0.5";
  schema->add(threshold);
  return schema;
}

ObserverFactory threshold_factory() {
  return [](const Settings& params) { return std::make_unique<ThresholdObserver>(params.real("threshold")); };
}

std::vector<std::string> names_of(const ParameterSchema& schema) {
  std::vector<std::string> names;
  for (const ParameterSpec& spec : schema.parameters()) names.push_back(spec.name);
  return names;
}

TEST(Registry, ObserverSchemaIsTheTriggerKeysThenItsOwn) {
  Registry registry;
  registry.add_observer({"coordination", "contacts per grain", threshold_schema()}, threshold_factory());
  const std::shared_ptr<const ParameterSchema> schema = registry.observer_schema("coordination");
  ASSERT_NE(schema, nullptr);
  EXPECT_EQ(names_of(*schema), (std::vector<std::string>{"type", "name", "every", "at", "after", "threshold"}));
  EXPECT_EQ(schema->exactly_one_groups(), (std::vector<std::vector<std::string>>{{"every", "at"}}));
}

TEST(Registry, MakesObserversFromValidatedParameters) {
  Registry registry;
  registry.add_observer({"coordination", "contacts per grain", threshold_schema()}, threshold_factory());
  const Settings params = SettingsBuilder("test.yaml", "")
                              .build(YAML::Load("{type: coordination, every: {steps: 2}, threshold: 0.25}"),
                                     *registry.observer_schema("coordination"));
  const std::unique_ptr<Observer> observer = registry.make_observer("coordination", params);
  const auto* made = dynamic_cast<const ThresholdObserver*>(observer.get());
  ASSERT_NE(made, nullptr);
  EXPECT_DOUBLE_EQ(made->threshold(), 0.25);
  EXPECT_TRUE(made->needs().contains(Need::contacts | Need::positions));
}

TEST(Registry, DuplicateObserverIsRejected) {
  Registry registry;
  registry.add_observer({"coordination", "", threshold_schema()}, threshold_factory());
  EXPECT_THROW(registry.add_observer({"coordination", "", threshold_schema()}, threshold_factory()),
               std::invalid_argument);
}

TEST(Registry, ObserverMayNotRedeclareACommonKey) {
  auto schema = std::make_shared<ParameterSchema>("bad", "");
  ParameterSpec every;
  every.name = "every";
  every.type = ParameterType::integer;
  schema->add(every);
  Registry registry;
  EXPECT_THROW(registry.add_observer({"bad", "", schema}, threshold_factory()), std::invalid_argument);
  EXPECT_FALSE(registry.has_observer("bad"));
}

TEST(Registry, ObserverWithoutOwnParametersGetsTheTriggerKeys) {
  Registry registry;
  registry.add_observer({"stress", "stress parts", nullptr}, threshold_factory());
  EXPECT_EQ(names_of(*registry.observer_schema("stress")), (std::vector<std::string>{"type", "name", "every", "at", "after"}));
  ASSERT_EQ(registry.observers().size(), 1u);
  EXPECT_NE(registry.observers()[0].schema, nullptr);
  EXPECT_TRUE(registry.observers()[0].schema->parameters().empty());
}

TEST(Registry, UnknownObserverType) {
  Registry registry;
  EXPECT_FALSE(registry.has_observer("coordination"));
  EXPECT_THROW((void)registry.observer_schema("coordination"), std::invalid_argument);
  EXPECT_THROW((void)registry.make_observer("coordination", Settings()), std::invalid_argument);
}

TEST(Registry, ObserversAreListedByName) {
  Registry registry;
  registry.add_observer({"stress", "", nullptr}, threshold_factory());
  registry.add_observer({"angles", "", nullptr}, threshold_factory());
  registry.add_observer({"coordination", "", threshold_schema()}, threshold_factory());
  std::vector<std::string> names;
  for (const ComponentInfo& info : registry.observers()) names.push_back(info.name);
  EXPECT_EQ(names, (std::vector<std::string>{"angles", "coordination", "stress"}));
  EXPECT_TRUE(registry.has_observer("angles"));
}

TEST(Registry, MakePhysicsWithoutAFactoryIsALogicError) {
  const Registry registry;
  EXPECT_THROW((void)registry.make_physics(Settings()), std::logic_error);
}

TEST(Registry, MakePhysicsCallsTheFactory) {
  Registry registry;
  registry.set_physics([](const Settings& scene, const Registry&) { return std::make_unique<StillPhysics>(scene.has("x") ? 1 : 7); });
  EXPECT_EQ(registry.make_physics(Settings())->particle_count(), 7u);
}

TEST(Registry, DuplicateForceTermOrSceneParameterIsRejected) {
  Registry registry;
  registry.add_force_term({"contact", "springs", nullptr});
  EXPECT_THROW(registry.add_force_term({"contact", "again", nullptr}), std::invalid_argument);
  ParameterSpec box;
  box.name = "box";
  registry.add_scene_parameter(box);
  EXPECT_THROW(registry.add_scene_parameter(box), std::invalid_argument);
  ASSERT_EQ(registry.force_terms().size(), 1u);
  EXPECT_NE(registry.force_terms()[0].schema, nullptr);  // a term without parameters gets an empty schema
}

TEST(Registry, CheckSceneRunsEveryCheckInOrder) {
  Registry registry;
  std::vector<int> calls;
  registry.add_scene_check([&](const Settings&) { calls.push_back(1); });
  registry.add_scene_check([&](const Settings&) { calls.push_back(2); });
  registry.check_scene(Settings());
  EXPECT_EQ(calls, (std::vector<int>{1, 2}));

  registry.add_scene_check([](const Settings& scene) { scene.fail("flow", "flow", "none"); });
  EXPECT_THROW(registry.check_scene(Settings()), ConfigError);
}

TEST(Registry, TriggerSchemaDeclaresTheCommonKeys) {
  const std::shared_ptr<const ParameterSchema> schema = Registry::trigger_schema();
  EXPECT_EQ(names_of(*schema), (std::vector<std::string>{"type", "name", "every", "at", "after"}));
  EXPECT_TRUE(schema->find("type")->required);
  EXPECT_EQ(schema->find("after")->default_value, "{}");

  const ParameterSchema& every = *schema->find("every")->section;
  EXPECT_EQ(every.exactly_one_groups(), (std::vector<std::vector<std::string>>{{"strain", "steps"}}));
  const Bounds strain = every.find("strain")->bounds;
  EXPECT_EQ(strain.min, 0.0);
  EXPECT_FALSE(strain.min_inclusive);  // every 0 strain would never advance
  EXPECT_EQ(every.find("steps")->bounds.min, 1.0);

  const ParameterSpec& strains = *schema->find("at")->section->find("strains");
  EXPECT_EQ(strains.type, ParameterType::real_list);
  EXPECT_EQ(strains.min_items, 1u);
  EXPECT_TRUE(strains.bounds.min_inclusive);

  const ParameterSpec& warm_up = *schema->find("after")->section->find("strain");
  EXPECT_EQ(warm_up.default_value, "0");
}

TEST(Registry, TriggerKeysValidateAsDeclared) {
  Registry registry;
  registry.add_observer({"coordination", "", threshold_schema()}, threshold_factory());
  const auto schema = registry.observer_schema("coordination");
  const SettingsBuilder builder("t.yaml", "");
  const Settings at = builder.build(YAML::Load("{type: coordination, at: {strains: [0.5, 1]}, after: {strain: 0.2}}"),
                                    *schema);
  EXPECT_EQ(at.section("at").reals("strains"), (std::vector<double>{0.5, 1.0}));
  EXPECT_DOUBLE_EQ(at.section("after").real("strain"), 0.2);
  EXPECT_THROW((void)builder.build(YAML::Load("{type: coordination, every: {strain: 0}}"), *schema), ConfigError);
  EXPECT_THROW((void)builder.build(YAML::Load("{type: coordination, at: {strains: []}}"), *schema), ConfigError);
  EXPECT_THROW((void)builder.build(YAML::Load("{type: coordination, every: {steps: 1, strain: 1}}"), *schema),
               ConfigError);
}

TEST(ParameterSchema, DuplicateParameterIsRejected) {
  ParameterSchema schema("s", "");
  ParameterSpec a;
  a.name = "a";
  schema.add(a);
  EXPECT_THROW(schema.add(a), std::invalid_argument);
  EXPECT_EQ(schema.find("b"), nullptr);
  EXPECT_EQ(to_string(ParameterType::real_or_auto), "real_or_auto");
  EXPECT_EQ(to_string(ParameterType::section_list), "section_list");
}

}  // namespace
}  // namespace thicket
