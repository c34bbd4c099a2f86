#include "thicket/framework/sweep_plan.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace thicket {
namespace {

class SweepPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() /
              ("thicket_sweep_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
               std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    std::ofstream(folder_ / "base.yaml") << "run: {steps: 1}\n";
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::string write(const std::string& text) const {
    const auto path = folder_ / "sweep.yaml";
    std::ofstream(path) << text;
    return path.string();
  }
  ConfigError error_of(const std::string& text) const {
    try {
      (void)read_sweep_plan(write(text));
    } catch (const ConfigError& error) {
      return error;
    }
    ADD_FAILURE() << "no ConfigError for:\n" << text;
    return ConfigError({}, "", "", "");
  }
  std::filesystem::path folder_;
};

TEST_F(SweepPlanTest, TheGridIsTheCartesianProductWithTheLastKeyFastest) {
  const SweepPlan plan = read_sweep_plan(write(
      "base: base.yaml\ngrid:\n  a.x: [1, 2, 3]\n  b: [low, high]\nset: {run.steps: 5, c: [1, 2]}\n"));
  EXPECT_EQ(plan.base_scene, (folder_ / "base.yaml").string());
  EXPECT_EQ(plan.output_dir, (folder_ / "sweep").string());  // default: the sweep file's stem
  ASSERT_EQ(plan.points.size(), 6u);
  EXPECT_EQ(plan.keys, (std::vector<std::string>{"a.x", "b"}));
  const auto value = [&](std::size_t point, const std::string& key) {
    for (const SceneOverride& o : plan.points[point].overrides) {
      if (o.key_path == key) return o.value;
    }
    return std::string("(none)");
  };
  EXPECT_EQ(plan.points[0].name, "point-0000");
  EXPECT_EQ(plan.points[5].name, "point-0005");
  EXPECT_EQ(value(0, "a.x"), "1");
  EXPECT_EQ(value(0, "b"), "low");
  EXPECT_EQ(value(1, "b"), "high");
  EXPECT_EQ(value(2, "a.x"), "2");
  EXPECT_EQ(value(5, "a.x"), "3");
  // `set` applies to every point, before the grid; a list value stays one override.
  EXPECT_EQ(value(3, "run.steps"), "5");
  EXPECT_EQ(value(3, "c"), "[1, 2]");
  // Each grid value knows where the sweep file wrote it (line 3 holds a.x, 1-based).
  EXPECT_EQ(plan.points[2].where[0].line, 3);
  EXPECT_EQ(plan.points[2].where[0].column, 12);
}

TEST_F(SweepPlanTest, AListOfGridsIsTheUnionOfTheirProductsInOrder) {
  // A volume-fraction range per friction coefficient, as the paper's sweeps need.
  const SweepPlan plan = read_sweep_plan(write(
      "base: base.yaml\n"
      "grid:\n"
      "  - {mu: [0.001], phi: [0.60, 0.62, 0.64]}\n"
      "  - {mu: [1.0], phi: [0.55, 0.57]}\n"
      "  - {clm: [10, 20]}\n"));
  ASSERT_EQ(plan.points.size(), 7u);
  EXPECT_EQ(plan.keys, (std::vector<std::string>{"mu", "phi", "clm"}));
  const auto values = [&](std::size_t point) {
    std::string text;
    for (const SceneOverride& o : plan.points[point].overrides) text += o.key_path + "=" + o.value + " ";
    return text;
  };
  EXPECT_EQ(values(0), "mu=0.001 phi=0.60 ");
  EXPECT_EQ(values(2), "mu=0.001 phi=0.64 ");
  EXPECT_EQ(values(3), "mu=1.0 phi=0.55 ");
  EXPECT_EQ(values(4), "mu=1.0 phi=0.57 ");
  EXPECT_EQ(values(6), "clm=20 ");
  EXPECT_EQ(plan.points[6].name, "point-0006");
  EXPECT_EQ(plan.points[4].where[1].line, 4);  // phi 0.57 is written on line 4
  // Each point knows the keys of its own block (a block may set fewer than the union).
  EXPECT_EQ(plan.points[6].grid_keys, (std::vector<std::string>{"clm"}));
  EXPECT_EQ(plan.points[6].where[0].line, 5);

  ConfigError error = error_of("base: base.yaml\ngrid:\n  - {a: [1]}\n  - {b: 2}\n");
  EXPECT_EQ(error.key_path(), "grid[1].b");
  EXPECT_EQ(error.where().line, 4);
  error = error_of("base: base.yaml\ngrid:\n  - {a: [1]}\n  - [1, 2]\n");
  EXPECT_EQ(error.key_path(), "grid[1]");
  error = error_of("base: base.yaml\ngrid: []\n");
  EXPECT_EQ(error.key_path(), "grid");
}

TEST_F(SweepPlanTest, MistakesNameTheFileLineAndKey) {
  ConfigError error = error_of("base: base.yaml\ngrid: {a: []}\n");
  EXPECT_EQ(error.key_path(), "grid.a");
  EXPECT_EQ(error.where().line, 2);
  error = error_of("base: missing.yaml\ngrid: {a: [1]}\n");
  EXPECT_EQ(error.key_path(), "base");
  error = error_of("base: base.yaml\ngird: {a: [1]}\n");
  EXPECT_EQ(error.key_path(), "gird");
  EXPECT_EQ(error.where().line, 2);
  error = error_of("base: base.yaml\n");
  EXPECT_EQ(error.key_path(), "grid");
  error = error_of("base: base.yaml\ngrid: {a: [1}\n");
  EXPECT_EQ(error.expected(), "valid YAML");
}

}  // namespace
}  // namespace thicket
