#include "thicket/framework/scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

#include "thicket/framework/registry.hpp"

namespace thicket {
namespace {

// A registry made up for these tests (no physics): the line and column numbers asserted below
// are counted by hand in the scene texts (1-based).

class IdleObserver : public Observer {
 public:
  [[nodiscard]] Needs needs() const override { return Need::contacts; }
  void observe(const SnapshotView& snapshot, Sink& sink) override { (void)snapshot; (void)sink; }
};

ParameterSpec spec(std::string name, ParameterType type, std::string doc, std::string default_value = "") {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  s.doc = std::move(doc);
  s.default_value = std::move(default_value);
  return s;
}

ParameterSpec positive(ParameterSpec s) {
  s.bounds.min = 0.0;
  s.bounds.min_inclusive = false;
  return s;
}

Registry test_registry() {
  Registry registry;
  auto particles = std::make_shared<ParameterSchema>("particles", "the grains");
  ParameterSpec count = spec("count", ParameterType::integer, "how many");
  count.required = true;
  count.bounds.min = 1.0;
  particles->add(count);
  ParameterSpec diameters = positive(spec("diameters", ParameterType::real_list, "species diameters", "[1, 1.4]"));
  diameters.min_items = 1;
  particles->add(diameters);
  ParameterSpec particles_spec = spec("particles", ParameterType::section, "the grains");
  particles_spec.required = true;
  particles_spec.section = particles;
  registry.add_scene_parameter(particles_spec);

  auto flow = std::make_shared<ParameterSchema>("flow", "simple shear");
  ParameterSpec shear_rate = positive(spec("shear_rate", ParameterType::real, "gdot"));
  shear_rate.required = true;
  flow->add(shear_rate);
  ParameterSpec flow_spec = spec("flow", ParameterType::section, "simple shear; absent = no flow");
  flow_spec.section = flow;
  registry.add_scene_parameter(flow_spec);
  registry.add_scene_parameter(spec("initial", ParameterType::path, "a state to start from"));

  auto contact = std::make_shared<ParameterSchema>("contact", "springs");
  contact->add(positive(spec("stiffness", ParameterType::real, "k_n", "1e4")));
  contact->add(spec("friction", ParameterType::real, "mu", "0"));
  registry.add_force_term({"contact", "springs", contact});
  auto drag = std::make_shared<ParameterSchema>("drag", "Stokes drag");
  drag->add(positive(spec("coefficient", ParameterType::real, "drag factor", "1")));
  registry.add_force_term({"drag", "Stokes drag", drag});

  auto coordination = std::make_shared<ParameterSchema>("coordination", "contacts per grain");
  ParameterSpec threshold = spec("threshold", ParameterType::real, "force threshold", "0");
  threshold.bounds.min = 0.0;
  coordination->add(threshold);
  registry.add_observer({"coordination", "contacts per grain", coordination},
                        [](const Settings&) { return std::make_unique<IdleObserver>(); });
  registry.add_observer({"stress", "stress parts", nullptr},
                        [](const Settings&) { return std::make_unique<IdleObserver>(); });

  // As the physics module would: a strain trigger needs flow.
  registry.add_scene_check([](const Settings& scene) {
    if (scene.has("flow")) return;
    for (const Settings& observer : scene.sections("observers")) {
      if (observer.has("every") && observer.section("every").has("strain")) {
        observer.section("every").fail("strain", "a steps trigger (there is no flow, so strain stays 0)",
                                       "a strain trigger");
      }
    }
  });
  return registry;
}

// Line by line: the numbers on the right are the line numbers asserted below.
const char* const base_scene =
    "run:\n"                       // 1
    "  steps: 100\n"               // 2
    "particles:\n"                 // 3
    "  count: 10\n"                // 4
    "forces:\n"                    // 5
    "  contact:\n"                 // 6
    "    stiffness: 1e3\n"         // 7
    "observers:\n"                 // 8
    "  - type: coordination\n"     // 9
    "    every: {steps: 10}\n"     // 10
    "  - type: stress\n"           // 11
    "    every: {steps: 5}\n";     // 12

class SceneTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = std::filesystem::temp_directory_path() /
              ("thicket_scene_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::string write(const std::string& text, const std::string& name = "scene.yaml") const {
    const std::filesystem::path path = folder_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  // The error loading `text` with `overrides` raises; a test failure if none.
  ConfigError load_error(const std::string& text, const std::vector<std::string>& arguments = {}) const {
    const std::string file = write(text);
    try {
      std::vector<SceneOverride> overrides;
      for (const std::string& argument : arguments) overrides.push_back(parse_override(argument));
      (void)load_scene(file, overrides, registry_);
    } catch (const ConfigError& error) {
      return error;
    }
    ADD_FAILURE() << "no ConfigError for:\n" << text;
    return ConfigError({}, "", "", "");
  }

  Scene load(const std::string& text, const std::vector<std::string>& arguments = {}) const {
    std::vector<SceneOverride> overrides;
    for (const std::string& argument : arguments) overrides.push_back(parse_override(argument));
    return load_scene(write(text), overrides, registry_);
  }

  void expect_in_file(const ConfigError& error, int line, int column, const std::string& key_path) const {
    EXPECT_EQ(error.where().file, (folder_ / "scene.yaml").string()) << error.what();
    EXPECT_EQ(error.where().line, line) << error.what();
    EXPECT_EQ(error.where().column, column) << error.what();
    EXPECT_EQ(error.key_path(), key_path) << error.what();
  }

  static void expect_in_override(const ConfigError& error, int column, const std::string& key_path) {
    EXPECT_EQ(error.where().file, "--set") << error.what();
    EXPECT_EQ(error.where().line, 1) << error.what();
    EXPECT_EQ(error.where().column, column) << error.what();
    EXPECT_EQ(error.key_path(), key_path) << error.what();
  }

  std::filesystem::path folder_;
  Registry registry_ = test_registry();
};

TEST_F(SceneTest, LoadsAndFillsTheFrameworkDefaults) {
  const Scene scene = load(base_scene);
  const Settings& root = scene.root;
  EXPECT_EQ(root.integer("seed"), 1);
  EXPECT_EQ(root.section("run").integer("steps"), 100);
  EXPECT_FALSE(root.section("run").has("strain"));
  EXPECT_EQ(root.section("output").text("file"), "");
  EXPECT_FALSE(root.section("output").boolean("overwrite"));
  EXPECT_TRUE(root.resolved()["plugins"].IsSequence());
  EXPECT_EQ(root.resolved()["plugins"].size(), 0u);

  const Settings& forces = root.section("forces");
  ASSERT_TRUE(forces.has("contact"));
  EXPECT_FALSE(forces.has("drag"));  // not named: off
  EXPECT_DOUBLE_EQ(forces.section("contact").real("stiffness"), 1e3);
  EXPECT_DOUBLE_EQ(forces.section("contact").real("friction"), 0.0);

  const std::vector<Settings>& observers = root.sections("observers");
  ASSERT_EQ(observers.size(), 2u);
  EXPECT_EQ(observers[0].text("type"), "coordination");
  EXPECT_EQ(observers[0].text("name"), "");
  EXPECT_DOUBLE_EQ(observers[0].real("threshold"), 0.0);
  EXPECT_DOUBLE_EQ(observers[0].section("after").real("strain"), 0.0);
  EXPECT_EQ(observers[1].section("every").integer("steps"), 5);
  EXPECT_FALSE(observers[1].has("at"));
}

TEST_F(SceneTest, ForcesAndObserversMayBeOmitted) {
  const Scene scene = load("run: {strain: 2}\nparticles: {count: 3}\n");
  EXPECT_TRUE(scene.root.section("forces").keys().empty());
  EXPECT_TRUE(scene.root.sections("observers").empty());
  EXPECT_DOUBLE_EQ(scene.root.section("run").real("strain"), 2.0);
}

TEST_F(SceneTest, MissingFileNamesTheFile) {
  const std::string file = (folder_ / "absent.yaml").string();
  try {
    (void)load_scene(file, {}, registry_);
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.where().file, file);
    EXPECT_EQ(error.where().line, 0);
    EXPECT_EQ(error.got(), "no such file");
    EXPECT_EQ(std::string(error.what()).rfind(file + ": ", 0), 0u) << error.what();
  }
}

TEST_F(SceneTest, MalformedYamlIsReportedAtTheParsersMark) {
  const std::string text = "run:\n  steps: [1, 2\nparticles: {count: 1}\n";
  // The independent reference: yaml-cpp's own exception for the same text (0-based mark).
  YAML::Mark parser_mark;
  std::string parser_message;
  try {
    (void)YAML::Load(text);
    FAIL() << "yaml-cpp accepted it";
  } catch (const YAML::ParserException& error) {
    parser_mark = error.mark;
    parser_message = error.msg;
  }
  const ConfigError error = load_error(text);
  // The parser notices the unclosed list only at the next key; the message names the key whose
  // value holds it.
  expect_in_file(error, parser_mark.line + 1, parser_mark.column + 1, "run");
  EXPECT_EQ(error.expected(), "valid YAML");
  EXPECT_EQ(error.got(), parser_message);
  EXPECT_GE(error.where().line, 2);  // not before the unclosed list
}

TEST_F(SceneTest, MalformedYamlInsideAValueNamesThatKey) {
  const ConfigError error = load_error("run: {steps: 1}\nparticles: {count: 1]\n");
  EXPECT_EQ(error.key_path(), "particles") << error.what();
  EXPECT_EQ(error.where().line, 2) << error.what();
}

TEST_F(SceneTest, TopLevelMustBeAMap) {
  const ConfigError list = load_error("- run\n- particles\n");
  expect_in_file(list, 1, 1, "");
  EXPECT_EQ(list.expected(), "a map of scene keys");
  EXPECT_EQ(list.got(), "a list of 2 items");
  EXPECT_EQ(load_error("").got(), "an empty document");
}

TEST_F(SceneTest, RunIsRequired) {
  const ConfigError error = load_error("particles: {count: 1}\n");
  expect_in_file(error, 1, 1, "run");
  EXPECT_EQ(error.got(), "nothing");
}

TEST_F(SceneTest, RunTakesExactlyOneOfStrainAndSteps) {
  const ConfigError error = load_error("run: {steps: 1, strain: 2}\nparticles: {count: 1}\n");
  expect_in_file(error, 1, 17, "run.strain");
  EXPECT_EQ(error.expected(), "exactly one of the keys 'strain', 'steps'");
}

TEST_F(SceneTest, ScenePathsAreRelativeToTheSceneFile) {
  const Scene scene = load("run: {steps: 1}\nparticles: {count: 1}\ninitial: state.h5\n");
  EXPECT_EQ(scene.root.text("initial"), (folder_ / "state.h5").string());
}

TEST_F(SceneTest, UnknownTopLevelKeySuggests) {
  const ConfigError error = load_error("run: {steps: 1}\nparticles: {count: 1}\nobserver: []\n");
  expect_in_file(error, 3, 1, "observer");
  EXPECT_EQ(error.got(), "'observer' (did you mean 'observers'?)");
}

TEST_F(SceneTest, UnknownObserverTypeListsTheTypes) {
  std::string text = base_scene;
  text.replace(text.find("coordination"), 12, "coordinaton");
  const ConfigError error = load_error(text);
  expect_in_file(error, 9, 11, "observers[0].type");
  EXPECT_EQ(error.expected(), "one of 'coordination', 'stress'");
  EXPECT_EQ(error.got(), "'coordinaton' (did you mean 'coordination'?)");
}

TEST_F(SceneTest, ObserverErrorCarriesTheListIndex) {
  std::string text = base_scene;
  text.replace(text.find("{steps: 5}"), 10, "{strain: -1}");
  const ConfigError error = load_error(text);
  expect_in_file(error, 12, 21, "observers[1].every.strain");
  EXPECT_EQ(error.expected(), "a real > 0");
  EXPECT_EQ(error.got(), "-1");
}

TEST_F(SceneTest, ObserverOwnParameterIsValidated) {
  std::string text = base_scene;
  text.replace(text.find("    every: {steps: 10}"), 22, "    every: {steps: 10}\n    treshold: 2");
  const ConfigError error = load_error(text);
  expect_in_file(error, 11, 5, "observers[0].treshold");
  EXPECT_EQ(error.got(), "'treshold' (did you mean 'threshold'?)");
}

TEST_F(SceneTest, ObserverNeedsExactlyOneOfEveryAndAt) {
  std::string none = base_scene;
  none.replace(none.find("    every: {steps: 5}\n"), 22, "    name: s\n");
  const ConfigError missing = load_error(none);
  expect_in_file(missing, 11, 5, "observers[1]");
  EXPECT_EQ(missing.expected(), "exactly one of the keys 'every', 'at'");

  const ConfigError both = load_error(std::string(base_scene) + "    at: {strains: [1]}\n");
  expect_in_file(both, 13, 5, "observers[1].at");
}

TEST_F(SceneTest, ObserverNamesMustDiffer) {
  const ConfigError error = load_error(std::string(base_scene) + "  - type: stress\n    every: {steps: 7}\n");
  expect_in_file(error, 13, 11, "observers[2].type");
  EXPECT_EQ(error.got(), "'stress', as observers[1]");
  // Naming the second one resolves it.
  const Scene scene = load(std::string(base_scene) + "  - type: stress\n    name: stress_fine\n    every: {steps: 1}\n");
  EXPECT_EQ(scene.root.sections("observers")[2].text("name"), "stress_fine");
}

TEST_F(SceneTest, ObserverNamesAreOneWordOfTheOutputGroup) {
  // '/' would make the name a path in the HDF5 file, '.' a key of another observer in the summary:
  // refused at validation, at observers[k].name, before any output exists.
  for (const std::string name : {"a/b", "a.b", "eta s", "/"}) {
    const ConfigError error =
        load_error(std::string(base_scene) + "  - type: stress\n    name: \"" + name + "\"\n    every: {steps: 7}\n");
    expect_in_file(error, 14, 11, "observers[2].name");
    EXPECT_NE(error.expected().find("letters, digits, '_' and '-'"), std::string::npos) << error.what();
    EXPECT_EQ(error.got(), "'" + name + "'");
  }
  const ConfigError by_override = load_error(base_scene, {"observers[0].name=x.y"});
  expect_in_override(by_override, 19, "observers[0].name");
  EXPECT_EQ(load(base_scene, {"observers[0].name=Z_fine-2"}).root.sections("observers")[0].text("name"), "Z_fine-2");
}

TEST_F(SceneTest, ASecondYamlDocumentIsAnErrorAtItsStart) {
  // Everything after '---' used to be dropped: here the run length and the observers.
  const ConfigError error = load_error("run: {steps: 1}\nparticles: {count: 10}\n---\nrun: {steps: 100}\n");
  expect_in_file(error, 4, 1, "");
  EXPECT_NE(error.expected().find("one YAML document"), std::string::npos) << error.what();
  EXPECT_EQ(error.got(), "document 2 (a map)");
  const ConfigError third = load_error("run: {steps: 1}\nparticles: {count: 10}\n---\n---\n  - x\n");
  expect_in_file(third, 5, 3, "");
  // A leading '---' and a trailing one hold nothing that is lost.
  EXPECT_EQ(load("---\nrun: {steps: 1}\nparticles: {count: 10}\n---\n").root.section("run").integer("steps"), 1);
}

TEST_F(SceneTest, AnOverrideIndexTooLargeForAnIndexIsAMalformedKeyPath) {
  const ConfigError error = load_error(base_scene, {"observers[99999999999999999999999].name=x"});
  expect_in_override(error, 1, "observers[99999999999999999999999].name");
  EXPECT_EQ(error.expected(), "a key path like forces.contact.stiffness");
}

TEST_F(SceneTest, RegistrySceneChecksRun) {
  std::string text = base_scene;
  text.replace(text.find("{steps: 5}"), 10, "{strain: 0.1}");
  const ConfigError error = load_error(text);
  expect_in_file(error, 12, 21, "observers[1].every.strain");
  EXPECT_EQ(error.expected(), "a steps trigger (there is no flow, so strain stays 0)");
}

TEST_F(SceneTest, AnObserverThatRequiresAForceTermIsRefusedWithoutIt) {
  // ComponentInfo::requires_force_terms: checked by the registry with the scene checks, at the
  // observer's type, before anything runs; the observer reads no force keys itself.
  registry_.add_observer({"dissipation", "work of the drag", nullptr, {"drag"}},
                         [](const Settings&) { return std::make_unique<IdleObserver>(); });
  const std::string text = std::string(base_scene) + "  - type: dissipation\n    every: {steps: 5}\n";
  const ConfigError error = load_error(text);
  expect_in_file(error, 13, 11, "observers[2].type");
  EXPECT_EQ(error.expected(), "a scene with forces.drag (a dissipation observer reads the drag term)");
  EXPECT_EQ(error.got(), "no forces.drag");
  EXPECT_EQ(load(text, {"forces.drag={}"}).root.sections("observers").size(), 3u);
}

TEST_F(SceneTest, OverridesAreAppliedAndValidated) {
  const Scene scene = load(base_scene, {"forces.contact.stiffness=2e4", "particles.diameters=[1,1.2]", "seed=7",
                                        "forces.drag={}", "flow.shear_rate=1", "observers[1].every.steps=3"});
  const Settings& root = scene.root;
  EXPECT_DOUBLE_EQ(root.section("forces").section("contact").real("stiffness"), 2e4);
  EXPECT_TRUE(root.section("forces").section("contact").given("stiffness"));
  EXPECT_EQ(root.section("particles").reals("diameters"), (std::vector<double>{1.0, 1.2}));
  EXPECT_EQ(root.integer("seed"), 7);
  ASSERT_TRUE(root.section("forces").has("drag"));  // switched on from the command line
  EXPECT_DOUBLE_EQ(root.section("forces").section("drag").real("coefficient"), 1.0);
  ASSERT_TRUE(root.has("flow"));
  EXPECT_DOUBLE_EQ(root.section("flow").real("shear_rate"), 1.0);
  EXPECT_EQ(root.sections("observers")[1].section("every").integer("steps"), 3);
}

TEST_F(SceneTest, OverridingOneAlternativeReplacesTheOther) {
  const Scene scene = load(base_scene, {"run.strain=0.5"});
  EXPECT_DOUBLE_EQ(scene.root.section("run").real("strain"), 0.5);
  EXPECT_FALSE(scene.root.section("run").has("steps"));
  // Two overrides that conflict are still a conflict, reported at the second.
  const ConfigError error = load_error(base_scene, {"run.strain=0.5", "run.steps=3"});
  expect_in_override(error, 1, "run.steps");
}

TEST_F(SceneTest, BadOverrideValueIsLocatedInTheArgument) {
  const ConfigError error = load_error(base_scene, {"forces.contact.stiffness=abc"});
  // "forces.contact.stiffness" is 24 characters: the value starts at column 26.
  expect_in_override(error, 26, "forces.contact.stiffness");
  EXPECT_STREQ(error.what(), "--set:1:26: forces.contact.stiffness: expected a real > 0, got 'abc'");
}

TEST_F(SceneTest, BadOverrideListElementIsLocatedAtTheElement) {
  // "particles.diameters=" is 20 characters; `-2` starts 3 characters into `[1,-2]`.
  const ConfigError error = load_error(base_scene, {"particles.diameters=[1,-2]"});
  expect_in_override(error, 24, "particles.diameters[1]");
  EXPECT_EQ(error.got(), "-2");
}

TEST_F(SceneTest, OverrideOfAnUnknownKeySuggests) {
  const ConfigError error = load_error(base_scene, {"forces.contact.stifness=2e4"});
  expect_in_override(error, 1, "forces.contact.stifness");
  EXPECT_EQ(error.got(), "'stifness' (did you mean 'stiffness'?)");

  const ConfigError created = load_error(base_scene, {"flow.shear=1"});
  expect_in_override(created, 1, "flow.shear");
  EXPECT_EQ(created.got(), "'shear' (did you mean 'shear_rate'?)");
}

TEST_F(SceneTest, OverrideCreatingASectionIsValidatedLikeTheFile) {
  // `flow={}` lacks the required shear rate; the value starts at column 6.
  const ConfigError error = load_error(base_scene, {"flow={}"});
  expect_in_override(error, 6, "flow.shear_rate");
  EXPECT_EQ(error.got(), "nothing");
}

TEST_F(SceneTest, OverrideWithMalformedYaml) {
  YAML::Mark parser_mark;
  try {
    (void)YAML::Load("[1,2");
    FAIL() << "yaml-cpp accepted it";
  } catch (const YAML::ParserException& error) {
    parser_mark = error.mark;
  }
  const ConfigError error = load_error(base_scene, {"particles.diameters=[1,2"});
  expect_in_override(error, 21 + parser_mark.column, "particles.diameters");
  EXPECT_EQ(error.expected(), "valid YAML");
}

TEST_F(SceneTest, OverrideThroughAValueThatIsNotAMap) {
  const ConfigError error = load_error(base_scene, {"run.steps.x=1"});
  expect_in_override(error, 1, "run.steps");
  EXPECT_EQ(error.expected(), "a map to set 'x' in");
  EXPECT_EQ(error.got(), "'100'");

  const ConfigError index = load_error(base_scene, {"observers[5].name=x"});
  expect_in_override(index, 1, "observers[5]");
}

TEST_F(SceneTest, ParseOverrideRejectsMalformedArguments) {
  for (const std::string argument : {"run.strain", "=3", "run..strain=1", "observers[x].name=a", "run.=1"}) {
    try {
      (void)parse_override(argument);
      ADD_FAILURE() << "accepted '" << argument << "'";
    } catch (const ConfigError& error) {
      expect_in_override(error, 1, error.key_path());
    }
  }
  const SceneOverride parsed = parse_override("observers[1].every.strain=0.5");
  EXPECT_EQ(parsed.key_path, "observers[1].every.strain");
  EXPECT_EQ(parsed.value, "0.5");
  EXPECT_EQ(parse_override("output.file=a=b.h5").value, "a=b.h5");  // only the first '=' splits
}

TEST_F(SceneTest, ResolvedYamlRoundTrips) {
  const Scene first = load(base_scene, {"forces.contact.friction=0.1", "particles.diameters=[1, 1.4000000000000001]"});
  const std::string resolved_file = write(first.resolved_yaml, "resolved.yaml");
  const Scene second = load_scene(resolved_file, {}, registry_);
  EXPECT_EQ(second.resolved_yaml, first.resolved_yaml);
  EXPECT_EQ(second.root.section("particles").reals("diameters"), first.root.section("particles").reals("diameters"));
  EXPECT_EQ(second.root.section("forces").section("contact").real("friction"), 0.1);
  // Everything is written out, defaults included.
  const YAML::Node tree = YAML::Load(first.resolved_yaml);
  EXPECT_EQ(tree["seed"].as<int>(), 1);
  EXPECT_EQ(tree["observers"][0]["after"]["strain"].as<double>(), 0.0);
  EXPECT_TRUE(tree["output"]["overwrite"].IsScalar());
}

TEST_F(SceneTest, PluginPathsAreReadBeforeTheRest) {
  // The observer type is unknown until the plugin is loaded: plugin paths must not fail on it.
  const std::string file =
      write("plugins: [lib/p.so, /opt/q.so]\nobservers: [{type: from_plugin, every: {steps: 1}}]\n");
  EXPECT_EQ(scene_plugin_paths(file, {}),
            (std::vector<std::string>{(folder_ / "lib/p.so").string(), "/opt/q.so"}));
  // A path typed in --set is relative to where it was typed, not to the scene.
  EXPECT_EQ(scene_plugin_paths(file, {parse_override("plugins=[x.so]")}), (std::vector<std::string>{"x.so"}));
  EXPECT_TRUE(scene_plugin_paths(write("run: {steps: 1}\n", "plain.yaml"), {}).empty());

  try {
    (void)scene_plugin_paths(write("plugins: [a.so, [b]]\n"), {});
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    expect_in_file(error, 1, 17, "plugins[1]");
  }
}

TEST_F(SceneTest, SceneSchemaHasTheFrameworkKeysAndTheRegistrys) {
  const ParameterSchema schema = scene_schema(registry_);
  for (const char* key : {"seed", "run", "particles", "flow", "initial", "forces", "plugins", "observers", "output"}) {
    EXPECT_NE(schema.find(key), nullptr) << key;
  }
  const ParameterSpec* forces = schema.find("forces");
  ASSERT_NE(forces, nullptr);
  ASSERT_NE(forces->section, nullptr);
  EXPECT_NE(forces->section->find("contact"), nullptr);
  EXPECT_NE(forces->section->find("drag"), nullptr);
  EXPECT_EQ(forces->default_value, "{}");
  const ParameterSpec* observers = schema.find("observers");
  ASSERT_NE(observers, nullptr);
  EXPECT_EQ(observers->variant_key, "type");
  EXPECT_EQ(observers->variants, (std::vector<std::string>{"coordination", "stress"}));
  const ParameterSpec* seed = schema.find("seed");
  ASSERT_NE(seed, nullptr);
  EXPECT_EQ(seed->default_value, "1");
  EXPECT_EQ(seed->bounds.min, 0.0);
}

}  // namespace
}  // namespace thicket

namespace thicket {
namespace {

// A registry with a preset `speed: slow | quick` over the test registry's keys.
class ScenePresetTest : public SceneTest {
 protected:
  void SetUp() override {
    SceneTest::SetUp();
    registry_.add_scene_preset(ScenePreset{
        "speed",
        "a test preset",
        {{"slow", "careful", {{"forces.contact.stiffness", "1e6", "forces.contact"}, {"seed", "5", ""}}},
         {"quick", "rough", {{"forces.contact.stiffness", "1e2", "forces.contact"},
                             {"forces.drag.coefficient", "3", "forces.drag"}}},
         {"broken", "fills a value the schema refuses", {{"forces.contact.stiffness", "-1", "forces.contact"}}},
         {"conditional", "a value that needs another",
          {{"forces.contact.stiffness", "2e5", "forces.contact"}, {"seed", "9", "", "forces.contact.friction", "0.5"}}}}});
  }
};

TEST_F(ScenePresetTest, FillsOnlyWhatTheSceneLeavesOutAndNeverTurnsATermOn) {
  const std::string scene_without_stiffness =
      "run: {steps: 10}\nparticles: {count: 10}\nforces: {contact: {friction: 0.5}}\nspeed: slow\n";
  const Scene slow = load(scene_without_stiffness);
  const Settings& contact = slow.root.section("forces").section("contact");
  EXPECT_DOUBLE_EQ(contact.real("stiffness"), 1e6);
  EXPECT_DOUBLE_EQ(contact.real("friction"), 0.5);
  EXPECT_EQ(slow.root.integer("seed"), 5);
  // The resolved scene written to the output holds the filled values.
  EXPECT_DOUBLE_EQ(YAML::Load(slow.resolved_yaml)["forces"]["contact"]["stiffness"].as<double>(), 1e6)
      << slow.resolved_yaml;
  // The file's value wins; so does --set over the preset.
  const Scene written = load(base_scene + std::string("speed: slow\n"));
  EXPECT_DOUBLE_EQ(written.root.section("forces").section("contact").real("stiffness"), 1e3);
  const Scene overridden = load(scene_without_stiffness, {"forces.contact.stiffness=7"});
  EXPECT_DOUBLE_EQ(overridden.root.section("forces").section("contact").real("stiffness"), 7.0);
  // `quick` names drag's coefficient, but the scene has no drag: no drag appears.
  const Scene rough = load("run: {steps: 10}\nparticles: {count: 10}\nforces: {contact: {}}\nspeed: quick\n");
  EXPECT_FALSE(rough.root.section("forces").has("drag"));
  EXPECT_DOUBLE_EQ(rough.root.section("forces").section("contact").real("stiffness"), 1e2);
}

TEST_F(ScenePresetTest, AValueWithAConditionIsFilledOnlyWhereItHolds) {
  EXPECT_EQ(load("run: {steps: 10}\nparticles: {count: 10}\nforces: {contact: {friction: 0.5}}\nspeed: conditional\n")
                .root.integer("seed"),
            9);
  EXPECT_EQ(load("run: {steps: 10}\nparticles: {count: 10}\nforces: {contact: {friction: 0.3}}\nspeed: conditional\n")
                .root.integer("seed"),
            1);
}

TEST_F(ScenePresetTest, AMistakeInAFilledValueIsReportedWhereThePresetIsChosen) {
  const ConfigError error =
      load_error("run: {steps: 10}\nparticles: {count: 10}\nforces: {contact: {}}\nspeed: broken\n");
  expect_in_file(error, 4, 8, "forces.contact.stiffness");
  // Chosen on the command line: reported there.
  const ConfigError from_set =
      load_error("run: {steps: 10}\nparticles: {count: 10}\nforces: {contact: {}}\n", {"speed=broken"});
  EXPECT_EQ(from_set.where().file, "--set") << from_set.what();
  EXPECT_EQ(from_set.key_path(), "forces.contact.stiffness");
}

TEST_F(ScenePresetTest, AnUnknownChoiceIsAConfigErrorAtItsKey) {
  const ConfigError error = load_error("run: {steps: 10}\nparticles: {count: 10}\nspeed: fastest\n");
  expect_in_file(error, 3, 8, "speed");
  EXPECT_NE(std::string(error.what()).find("slow"), std::string::npos) << error.what();
}

}  // namespace
}  // namespace thicket
