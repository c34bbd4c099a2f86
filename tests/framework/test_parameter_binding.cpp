// A typed struct bound to its keys: the schema's defaults are written from the struct's
// initialisers, and a validated section reads back into the struct.
#include "thicket/framework/parameter_binding.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/settings.hpp"

namespace thicket {
namespace {

TEST(DefaultText, WritesNumbersAsAScientistWouldAndReadsBackBitwise) {
  EXPECT_EQ(default_text(1e4), "1e4");
  EXPECT_EQ(default_text(1e-3), "1e-3");
  EXPECT_EQ(default_text(1e12), "1e12");
  EXPECT_EQ(default_text(100.0), "100");
  EXPECT_EQ(default_text(0.05), "0.05");
  EXPECT_EQ(default_text(0.0), "0");
  EXPECT_EQ(default_text(1.0), "1");
  EXPECT_EQ(default_text(2.5e6), "2500000");  // the shorter of the two forms, fixed on a tie
  EXPECT_EQ(default_text(2.5e16), "2.5e16");
  EXPECT_EQ(default_text(-3e-7), "-3e-7");
  EXPECT_EQ(default_text(2.0 / 7.0), "0.2857142857142857");
  for (const double value : {2.0 / 7.0, 1e4, 1e-3, 0.15, 2.5e6, 1.0 / 3.0, 6.02214076e23, 1e-300}) {
    EXPECT_EQ(YAML::Load(default_text(value)).as<double>(), value) << default_text(value);
  }
  EXPECT_EQ(default_text(std::int64_t{16}), "16");
  EXPECT_EQ(default_text(true), "true");
  EXPECT_EQ(default_text(std::vector<double>{1.0, 1.4}), "[1, 1.4]");
  EXPECT_EQ(default_text(Vec3(0, 0, 0)), "[0, 0, 0]");
}

enum class Shape { round, square };

struct Inner {
  double width = 0.1;
};

struct Example {
  double stiffness = 1e4;
  bool stiffness_is_auto = false;
  std::int64_t bins = 40;
  bool log_bins = false;
  Shape shape = Shape::square;
  std::optional<double> until;
  double per_mass = 0.0;  // 0: not given
  std::vector<double> diameters{1.0, 1.4};
  std::optional<Inner> rule;
  Inner always;
};

ParameterBinding<Example> example_binding() {
  ParameterBinding<Example> binding("example", "every kind of key");
  binding.real_or_auto(&Example::stiffness, &Example::stiffness_is_auto, "stiffness", "k").greater_than(0.0);
  binding.integer(&Example::bins, "bins", "n").at_least(1.0);
  binding.flag(&Example::log_bins, "log_bins", "log");
  binding.choice(&Example::shape, "shape", "s", {{"round", Shape::round}, {"square", Shape::square}});
  binding.optional_real(&Example::until, "until", "u");
  binding.real_if_given(&Example::per_mass, "per_mass", "g");
  binding.reals(&Example::diameters, "diameters", "d").greater_than(0.0);
  ParameterBinding<Inner> inner("rule", "inner");
  inner.real(&Inner::width, "width", "w").greater_than(0.0);
  binding.section(&Example::rule, inner, "rule", "an optional section");
  binding.section(&Example::always, inner, "always", "a section with defaults");
  return binding;
}

Example read(const std::string& yaml) {
  const ParameterBinding<Example> binding = example_binding();
  const Settings settings = SettingsBuilder("example.yaml", ".").build(YAML::Load(yaml), *binding.schema());
  return binding.read(settings);
}

TEST(ParameterBinding, TheSchemaTakesEachDefaultFromTheStruct) {
  const auto schema = example_binding().schema();
  EXPECT_EQ(schema->find("stiffness")->default_value, "1e4");
  EXPECT_EQ(schema->find("stiffness")->type, ParameterType::real_or_auto);
  EXPECT_EQ(schema->find("bins")->default_value, "40");
  EXPECT_EQ(schema->find("log_bins")->default_value, "false");
  EXPECT_EQ(schema->find("shape")->default_value, "square");
  EXPECT_EQ(schema->find("shape")->choices, (std::vector<std::string>{"round", "square"}));
  EXPECT_EQ(schema->find("until")->default_value, "");
  EXPECT_EQ(schema->find("per_mass")->default_value, "");
  EXPECT_EQ(schema->find("diameters")->default_value, "[1, 1.4]");
  EXPECT_EQ(schema->find("rule")->default_value, "");
  EXPECT_EQ(schema->find("always")->default_value, "{}");
  EXPECT_EQ(schema->find("always")->section->find("width")->default_value, "0.1");
  EXPECT_TRUE(schema->find("stiffness")->bounds.min.has_value());
}

TEST(ParameterBinding, AnEmptySectionReadsBackTheStructsDefaults) {
  const Example example = read("{}");
  const Example defaults;
  EXPECT_EQ(example.stiffness, defaults.stiffness);
  EXPECT_FALSE(example.stiffness_is_auto);
  EXPECT_EQ(example.bins, defaults.bins);
  EXPECT_EQ(example.shape, defaults.shape);
  EXPECT_FALSE(example.until.has_value());
  EXPECT_EQ(example.per_mass, 0.0);
  EXPECT_EQ(example.diameters, defaults.diameters);
  EXPECT_FALSE(example.rule.has_value());
  EXPECT_EQ(example.always.width, 0.1);
}

TEST(ParameterBinding, GivenKeysReadIntoTheirMembers) {
  const Example example = read(
      "{stiffness: auto, bins: 7, log_bins: true, shape: round, until: 2.5, per_mass: 3, diameters: [1, 2, 3], "
      "rule: {width: 0.5}, always: {width: 0.25}}");
  EXPECT_TRUE(example.stiffness_is_auto);
  EXPECT_EQ(example.stiffness, 1e4);  // `auto` leaves the number alone
  EXPECT_EQ(example.bins, 7);
  EXPECT_TRUE(example.log_bins);
  EXPECT_EQ(example.shape, Shape::round);
  EXPECT_EQ(example.until, 2.5);
  EXPECT_EQ(example.per_mass, 3.0);
  EXPECT_EQ(example.diameters, (std::vector<double>{1, 2, 3}));
  ASSERT_TRUE(example.rule.has_value());
  EXPECT_EQ(example.rule->width, 0.5);
  EXPECT_EQ(example.always.width, 0.25);
  EXPECT_EQ(read("{stiffness: 5}").stiffness, 5.0);
}

TEST(ParameterBinding, ValidationUsesTheBoundsItDeclared) {
  try {
    (void)read("{bins: 0}");
    FAIL() << "bins: 0 accepted";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.key_path(), "bins");
  }
  EXPECT_THROW((void)read("{shape: oval}"), ConfigError);
  EXPECT_THROW((void)read("{rule: {width: -1}}"), ConfigError);
}

TEST(ParameterBinding, ARequiredKeyHasNoDefault) {
  ParameterBinding<Inner> binding("inner", "doc");
  binding.real(&Inner::width, "width", "w").is_required();
  const auto schema = binding.schema();
  EXPECT_TRUE(schema->find("width")->required);
  EXPECT_EQ(schema->find("width")->default_value, "");
  EXPECT_THROW((void)SettingsBuilder("x.yaml", ".").build(YAML::Load("{}"), *schema), ConfigError);
}

}  // namespace
}  // namespace thicket
