#include "thicket/framework/settings.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace thicket {
namespace {

// The schemas here are made up for the tests, so they do not move when physics changes.
// Every expected line and column below is counted by hand in the YAML text (1-based).

ParameterSpec spec(std::string name, ParameterType type, std::string default_value = "") {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  s.doc = "test parameter";
  s.default_value = std::move(default_value);
  return s;
}

ParameterSpec positive(ParameterSpec s) {
  s.bounds.min = 0.0;
  s.bounds.min_inclusive = false;
  return s;
}

ParameterSpec at_least(ParameterSpec s, double min) {
  s.bounds.min = min;
  return s;
}

ParameterSpec section_of(std::string name, std::shared_ptr<const ParameterSchema> schema, std::string default_value = "") {
  ParameterSpec s = spec(std::move(name), ParameterType::section, std::move(default_value));
  s.section = std::move(schema);
  return s;
}

std::shared_ptr<const ParameterSchema> contact_schema() {
  auto schema = std::make_shared<ParameterSchema>("contact", "a contact model");
  schema->add(positive(spec("stiffness", ParameterType::real, "1e4")));
  schema->add(at_least(spec("friction", ParameterType::real, "0"), 0.0));
  ParameterSpec model = spec("model", ParameterType::choice, "hooke");
  model.choices = {"hertz", "hooke"};
  schema->add(model);
  return schema;
}

std::shared_ptr<const ParameterSchema> circle_schema() {
  auto every = std::make_shared<ParameterSchema>("every", "");
  every->add(positive(spec("strain", ParameterType::real)));
  auto schema = std::make_shared<ParameterSchema>("circle", "");
  ParameterSpec kind = spec("kind", ParameterType::text);
  kind.required = true;
  schema->add(kind);
  schema->add(positive(spec("radius", ParameterType::real, "1")));
  schema->add(section_of("every", every));
  return schema;
}

std::shared_ptr<const ParameterSchema> square_schema() {
  auto schema = std::make_shared<ParameterSchema>("square", "");
  ParameterSpec kind = spec("kind", ParameterType::text);
  kind.required = true;
  schema->add(kind);
  ParameterSpec side = positive(spec("side", ParameterType::real));
  side.required = true;
  schema->add(side);
  return schema;
}

ParameterSchema test_schema() {
  ParameterSchema schema("test", "a made-up scene");
  ParameterSpec count = at_least(spec("count", ParameterType::integer), 1.0);
  count.required = true;
  schema.add(count);
  ParameterSpec diameters = positive(spec("diameters", ParameterType::real_list, "[1, 1.4]"));
  diameters.min_items = 1;
  diameters.max_items = 2;
  schema.add(diameters);
  schema.add(positive(spec("box", ParameterType::vector3)));
  schema.add(positive(spec("timestep", ParameterType::real_or_auto, "auto")));
  schema.add(spec("verbose", ParameterType::boolean, "false"));
  schema.add(spec("label", ParameterType::text, "\"\""));
  schema.add(spec("initial", ParameterType::path));
  schema.add(spec("plugins", ParameterType::path_list, "[]"));
  schema.add(section_of("contact", contact_schema()));

  auto flow = std::make_shared<ParameterSchema>("flow", "");
  ParameterSpec shear_rate = positive(spec("shear_rate", ParameterType::real));
  shear_rate.required = true;
  flow->add(shear_rate);
  ParameterSpec direction = spec("direction", ParameterType::choice, "x");
  direction.choices = {"x", "z"};
  flow->add(direction);
  schema.add(section_of("flow", flow));

  auto run = std::make_shared<ParameterSchema>("run", "");
  run->add(positive(spec("strain", ParameterType::real)));
  run->add(at_least(spec("steps", ParameterType::integer), 1.0));
  run->exactly_one_of({"strain", "steps"});
  schema.add(section_of("run", run));

  auto output = std::make_shared<ParameterSchema>("output", "");
  output->add(spec("file", ParameterType::text, "out.h5"));
  output->add(spec("overwrite", ParameterType::boolean, "false"));
  schema.add(section_of("output", output, "{}"));

  ParameterSpec shapes = spec("shapes", ParameterType::section_list, "[]");
  shapes.variant_key = "kind";
  shapes.variants = {"circle", "square"};
  shapes.variant_schema = [](const std::string& kind) { return kind == "circle" ? circle_schema() : square_schema(); };
  schema.add(shapes);

  schema.at_most_one_of({"box", "initial"});
  return schema;
}

Settings build(const std::string& yaml) {
  return SettingsBuilder("test.yaml", "/scenes").build(YAML::Load(yaml), test_schema());
}

// The error building `yaml` raises; a test failure if it raises none.
ConfigError build_error(const std::string& yaml) {
  try {
    (void)build(yaml);
  } catch (const ConfigError& error) {
    return error;
  }
  ADD_FAILURE() << "no ConfigError for:\n" << yaml;
  return ConfigError({}, "", "", "");
}

void expect_at(const ConfigError& error, int line, int column, const std::string& key_path) {
  EXPECT_EQ(error.where().file, "test.yaml") << error.what();
  EXPECT_EQ(error.where().line, line) << error.what();
  EXPECT_EQ(error.where().column, column) << error.what();
  EXPECT_EQ(error.key_path(), key_path) << error.what();
}

TEST(Settings, FillsDefaultsAndTellsThemFromWrittenKeys) {
  const Settings s = build("count: 10\ncontact:\n  friction: 0.5\n");
  EXPECT_EQ(s.integer("count"), 10);
  EXPECT_TRUE(s.given("count"));
  EXPECT_EQ(s.reals("diameters"), (std::vector<double>{1.0, 1.4}));
  EXPECT_TRUE(s.has("diameters"));
  EXPECT_FALSE(s.given("diameters"));
  EXPECT_TRUE(s.is_auto("timestep"));
  EXPECT_FALSE(s.boolean("verbose"));
  EXPECT_EQ(s.text("label"), "");

  const Settings& contact = s.section("contact");
  EXPECT_DOUBLE_EQ(contact.real("friction"), 0.5);
  EXPECT_TRUE(contact.given("friction"));
  EXPECT_DOUBLE_EQ(contact.real("stiffness"), 1e4);
  EXPECT_FALSE(contact.given("stiffness"));
  EXPECT_EQ(contact.text("model"), "hooke");
  EXPECT_EQ(contact.key_path("stiffness"), "contact.stiffness");
}

TEST(Settings, AbsentSectionWithoutDefaultIsAbsentAndDefaultedSectionIsFilled) {
  const Settings s = build("count: 1\n");
  EXPECT_FALSE(s.has("contact"));  // e.g. a force term switched off
  EXPECT_FALSE(s.has("flow"));     // absent although it has a required key: nobody asked for it
  EXPECT_FALSE(s.has("box"));
  ASSERT_TRUE(s.has("output"));
  EXPECT_FALSE(s.given("output"));
  EXPECT_EQ(s.section("output").text("file"), "out.h5");
  EXPECT_FALSE(s.section("output").boolean("overwrite"));
  EXPECT_TRUE(s.sections("shapes").empty());
}

TEST(Settings, EmptySectionMeansAllDefaults) {
  for (const char* yaml : {"count: 1\ncontact: {}\n", "count: 1\ncontact:\n"}) {
    const Settings s = build(yaml);
    ASSERT_TRUE(s.has("contact")) << yaml;
    EXPECT_DOUBLE_EQ(s.section("contact").real("stiffness"), 1e4);
  }
}

TEST(Settings, KeysInSchemaOrder) {
  const Settings s = build("run: {steps: 5}\ncount: 1\n");
  EXPECT_EQ(s.keys(), (std::vector<std::string>{"count", "diameters", "timestep", "verbose", "label", "plugins",
                                                "run", "output", "shapes"}));
}

TEST(Settings, WrongTypeIsLocatedAtTheValue) {
  const ConfigError error = build_error("count: 10\ncontact:\n  stiffness: abc\n");
  expect_at(error, 3, 14, "contact.stiffness");
  EXPECT_EQ(error.expected(), "a real > 0");
  EXPECT_EQ(error.got(), "'abc'");
  EXPECT_STREQ(error.what(), "test.yaml:3:14: contact.stiffness: expected a real > 0, got 'abc'");
}

TEST(Settings, OutOfRangeShowsTheBoundAndTheNumber) {
  const ConfigError error = build_error("count: 10\ncontact:\n  stiffness: -3\n");
  expect_at(error, 3, 14, "contact.stiffness");
  EXPECT_STREQ(error.what(), "test.yaml:3:14: contact.stiffness: expected a real > 0, got -3");
}

TEST(Settings, InclusiveBoundAcceptsTheBoundItself) {
  EXPECT_DOUBLE_EQ(build("count: 1\ncontact: {friction: 0}\n").section("contact").real("friction"), 0.0);
  const ConfigError error = build_error("count: 1\ncontact: {friction: -0.1}\n");
  expect_at(error, 2, 21, "contact.friction");
  EXPECT_EQ(error.expected(), "a real >= 0");
}

TEST(Settings, NonFiniteRealIsRejected) {
  const ConfigError error = build_error("count: 1\ncontact: {stiffness: .inf}\n");
  expect_at(error, 2, 22, "contact.stiffness");
  EXPECT_EQ(error.expected(), "a finite real");
}

TEST(Settings, IntegerMustBeWhole) {
  const ConfigError error = build_error("count: 2.5\n");
  expect_at(error, 1, 8, "count");
  EXPECT_EQ(error.expected(), "a whole number >= 1");
  EXPECT_EQ(error.got(), "'2.5'");
  EXPECT_EQ(build("count: 1e3\n").integer("count"), 1000);
  expect_at(build_error("count: 0\n"), 1, 8, "count");
}

TEST(Settings, UnknownKeySuggestsTheNearestAndListsTheKnown) {
  const ConfigError error = build_error("count: 1\ncontact:\n  stifness: 2\n");
  expect_at(error, 3, 3, "contact.stifness");
  EXPECT_EQ(error.expected(), "one of the keys 'stiffness', 'friction', 'model'");
  EXPECT_EQ(error.got(), "'stifness' (did you mean 'stiffness'?)");
}

TEST(Settings, UnknownKeyFarFromAnyKnownHasNoSuggestion) {
  const ConfigError error = build_error("count: 1\ntemperature: 300\n");
  expect_at(error, 2, 1, "temperature");
  EXPECT_EQ(error.got(), "'temperature'");
}

TEST(Settings, TransposedLettersCountAsOneEdit) {
  const ConfigError error = build_error("count: 1\nrun: {strian: 1}\n");
  expect_at(error, 2, 7, "run.strian");
  EXPECT_EQ(error.got(), "'strian' (did you mean 'strain'?)");
}

TEST(Settings, MissingRequiredKeyIsLocatedAtItsParentMap) {
  const ConfigError top = build_error("contact:\n  friction: 0.1\n");
  expect_at(top, 1, 1, "count");
  EXPECT_EQ(top.expected(), "key 'count' (a whole number >= 1)");
  EXPECT_EQ(top.got(), "nothing");

  const ConfigError nested = build_error("count: 1\nflow:\n  direction: z\n");
  expect_at(nested, 3, 3, "flow.shear_rate");
  EXPECT_EQ(nested.got(), "nothing");
}

TEST(Settings, ExactlyOneOfRejectsBothAndNone) {
  const ConfigError both = build_error("count: 1\nrun:\n  strain: 1\n  steps: 10\n");
  expect_at(both, 4, 3, "run.steps");
  EXPECT_EQ(both.expected(), "exactly one of the keys 'strain', 'steps'");
  EXPECT_EQ(both.got(), "'strain' and 'steps' together");

  const ConfigError none = build_error("count: 1\nrun: {}\n");
  expect_at(none, 2, 6, "run");
  EXPECT_EQ(none.got(), "none of them");
}

TEST(Settings, AtMostOneOfRejectsTwo) {
  const ConfigError error = build_error("count: 1\nbox: [1, 1, 1]\ninitial: a.h5\n");
  expect_at(error, 3, 1, "initial");
  EXPECT_EQ(error.expected(), "at most one of the keys 'box', 'initial'");
}

TEST(Settings, ChoiceListsTheAllowedValues) {
  const ConfigError error = build_error("count: 1\ncontact:\n  model: herz\n");
  expect_at(error, 3, 10, "contact.model");
  EXPECT_EQ(error.expected(), "one of 'hertz', 'hooke'");
  EXPECT_EQ(error.got(), "'herz' (did you mean 'hertz'?)");
}

TEST(Settings, BooleanAndText) {
  const ConfigError error = build_error("count: 1\nverbose: maybe\n");
  expect_at(error, 2, 10, "verbose");
  EXPECT_EQ(error.expected(), "true or false");
  EXPECT_TRUE(build("count: 1\nverbose: true\n").boolean("verbose"));
  expect_at(build_error("count: 1\nlabel: [a]\n"), 2, 8, "label");
}

TEST(Settings, RealListChecksEachElementAndTheCount) {
  const ConfigError element = build_error("count: 1\ndiameters: [1, -2]\n");
  expect_at(element, 2, 16, "diameters[1]");
  EXPECT_EQ(element.expected(), "a real > 0");
  EXPECT_EQ(element.got(), "-2");

  const ConfigError count = build_error("count: 1\ndiameters: [1, 2, 3]\n");
  expect_at(count, 2, 12, "diameters");
  EXPECT_EQ(count.expected(), "a list of reals > 0 (1 to 2)");
  EXPECT_EQ(count.got(), "a list of 3 items");

  expect_at(build_error("count: 1\ndiameters: []\n"), 2, 12, "diameters");
  EXPECT_EQ(build("count: 1\ndiameters: [0.5]\n").reals("diameters"), (std::vector<double>{0.5}));
}

TEST(Settings, Vector3NeedsThreeReals) {
  const ConfigError error = build_error("count: 1\nbox: [1, 2]\n");
  expect_at(error, 2, 6, "box");
  EXPECT_EQ(error.expected(), "a list of 3 reals [x, y, z]");
  EXPECT_EQ(error.got(), "a list of 2 items");
  const Vec3 box = build("count: 1\nbox: [1, 2, 3.5]\n").vector3("box");
  EXPECT_EQ(box, Vec3(1.0, 2.0, 3.5));
  expect_at(build_error("count: 1\nbox: [1, 0, 3]\n"), 2, 10, "box[1]");
}

TEST(Settings, RealOrAuto) {
  const Settings s = build("count: 1\ntimestep: 1e-4\n");
  EXPECT_FALSE(s.is_auto("timestep"));
  EXPECT_DOUBLE_EQ(s.real("timestep"), 1e-4);
  const ConfigError error = build_error("count: 1\ntimestep: fast\n");
  expect_at(error, 2, 11, "timestep");
  EXPECT_EQ(error.expected(), "a real > 0 or 'auto'");
}

TEST(Settings, RelativePathsAreResolvedAgainstTheBaseDirectory) {
  const Settings s = build("count: 1\ninitial: state.h5\nplugins: [a.so, ../lib/b.so, /opt/c.so]\n");
  EXPECT_EQ(s.text("initial"), "/scenes/state.h5");
  EXPECT_EQ(s.resolved()["plugins"].as<std::vector<std::string>>(),
            (std::vector<std::string>{"/scenes/a.so", "/lib/b.so", "/opt/c.so"}));
  EXPECT_EQ(build("count: 1\ninitial: /data/x.h5\n").text("initial"), "/data/x.h5");
}

TEST(Settings, SectionListPicksEachItemsSchemaByVariant) {
  const Settings s = build("count: 1\nshapes:\n  - kind: circle\n  - kind: square\n    side: 2\n");
  const std::vector<Settings>& shapes = s.sections("shapes");
  ASSERT_EQ(shapes.size(), 2u);
  EXPECT_DOUBLE_EQ(shapes[0].real("radius"), 1.0);
  EXPECT_FALSE(shapes[0].has("side"));
  EXPECT_DOUBLE_EQ(shapes[1].real("side"), 2.0);
  EXPECT_EQ(shapes[1].key_path("side"), "shapes[1].side");
}

TEST(Settings, SectionListErrorsCarryTheItemIndex) {
  const ConfigError value = build_error("count: 1\nshapes:\n  - kind: circle\n    radius: 2\n  - kind: square\n    side: 0\n");
  expect_at(value, 6, 11, "shapes[1].side");

  const ConfigError nested = build_error("count: 1\nshapes:\n  - kind: circle\n    every: {strain: -1}\n");
  expect_at(nested, 4, 21, "shapes[0].every.strain");
}

TEST(Settings, UnknownVariantListsTheVariants) {
  const ConfigError error = build_error("count: 1\nshapes:\n  - kind: circle\n  - kind: sqare\n");
  expect_at(error, 4, 11, "shapes[1].kind");
  EXPECT_EQ(error.expected(), "one of 'circle', 'square'");
  EXPECT_EQ(error.got(), "'sqare' (did you mean 'square'?)");
}

TEST(Settings, MissingVariantKeyIsLocatedAtTheItem) {
  const ConfigError error = build_error("count: 1\nshapes:\n  - radius: 2\n");
  expect_at(error, 3, 5, "shapes[0].kind");
  EXPECT_EQ(error.got(), "nothing");
}

TEST(Settings, SectionListItemMustBeAMap) {
  expect_at(build_error("count: 1\nshapes: [circle]\n"), 2, 10, "shapes[0]");
}

TEST(Settings, DuplicateKeyIsAnError) {
  const ConfigError error = build_error("count: 1\ncount: 2\n");
  expect_at(error, 2, 1, "count");
  EXPECT_EQ(error.expected(), "each key once");
}

TEST(Settings, EmptyValueIsLocatedAtItsKey) {
  const ConfigError error = build_error("diameters: [1]\ncount:\n");
  expect_at(error, 2, 1, "count");
  EXPECT_EQ(error.got(), "an empty value");
}

TEST(Settings, FirstMistakeInDocumentOrder) {
  // Two mistakes: the one on line 2 is reported, not the one on line 3 nor the missing key.
  const ConfigError error = build_error("verbose: true\nlabel: {a: 1}\nbox: 7\n");
  expect_at(error, 2, 8, "label");
}

TEST(Settings, SectionMustBeAMap) {
  const ConfigError error = build_error("count: 1\ncontact: 5\n");
  expect_at(error, 2, 10, "contact");
  EXPECT_EQ(error.expected(), "a map of contact keys");
}

TEST(Settings, FailPointsAtTheKeyOrAtTheSectionForDefaults) {
  const Settings s = build("count: 1\ncontact:\n  friction: 0.5\n");
  const Settings& contact = s.section("contact");
  try {
    contact.fail("friction", "a friction below 0.3 with this model", "0.5");
    FAIL() << "fail() returned";
  } catch (const ConfigError& error) {
    expect_at(error, 3, 13, "contact.friction");
    EXPECT_EQ(error.expected(), "a friction below 0.3 with this model");
  }
  // A defaulted key has no place in the file: its section's place stands in.
  const SourceLocation defaulted = contact.location("stiffness");
  EXPECT_EQ(defaulted.line, 3);
  EXPECT_EQ(defaulted.column, 3);
}

TEST(Settings, ReadingAnUnsetKeyIsAProgrammingError) {
  const Settings s = build("count: 1\n");
  EXPECT_THROW((void)s.real("box"), std::logic_error);
  EXPECT_THROW((void)s.section("contact"), std::logic_error);
  EXPECT_THROW((void)s.real("label"), std::logic_error);  // text, not a real
}

TEST(Settings, ResolvedTreeHoldsDefaultsAndReadsBackTheSame) {
  const Settings s = build("count: 3\ncontact: {stiffness: 0.1}\nshapes: [{kind: square, side: 2}]\n");
  const YAML::Node& resolved = s.resolved();
  EXPECT_EQ(resolved["contact"]["friction"].as<double>(), 0.0);
  EXPECT_EQ(resolved["output"]["file"].as<std::string>(), "out.h5");
  EXPECT_EQ(resolved["shapes"][0]["side"].as<double>(), 2.0);
  // 0.1 is written in its shortest form, which reads back as the same double.
  EXPECT_EQ(resolved["contact"]["stiffness"].Scalar(), "0.1");

  YAML::Emitter emitter;
  emitter << resolved;
  const Settings again = SettingsBuilder("again.yaml", "/scenes").build(YAML::Load(emitter.c_str()), test_schema());
  YAML::Emitter emitter_again;
  emitter_again << again.resolved();
  EXPECT_EQ(std::string(emitter.c_str()), std::string(emitter_again.c_str()));
}

TEST(Settings, OverrideOriginsLocateValuesInTheArgument) {
  // As scene.cpp does for `--set contact.stiffness=[1,x]`: the value is parsed on its own (so
  // its marks count from the value's start) and put into the tree; the key path has 17
  // characters, so the value starts at column 19 of the argument.
  YAML::Node root = YAML::Load("count: 1\ncontact: {stiffness: 1}\n");
  root["contact"]["stiffness"] = YAML::Load("abc");
  root["contact"]["frition"] = YAML::Load("0.1");  // a key the override created
  const std::vector<OverrideOrigin> origins{{"contact.stiffness", 19}, {"contact.frition", 17}};
  try {
    (void)SettingsBuilder("test.yaml", "/scenes", origins).build(root, test_schema());
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.where().file, "--set");
    EXPECT_EQ(error.where().line, 1);
    EXPECT_EQ(error.where().column, 19);
    EXPECT_EQ(error.key_path(), "contact.stiffness");
  }
  root["contact"]["stiffness"] = YAML::Load("2");
  try {
    (void)SettingsBuilder("test.yaml", "/scenes", origins).build(root, test_schema());
    FAIL() << "no error";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.where().file, "--set");
    EXPECT_EQ(error.where().column, 1);  // a key error points at the argument's start
    EXPECT_EQ(error.got(), "'frition' (did you mean 'friction'?)");
  }
}

}  // namespace
}  // namespace thicket
