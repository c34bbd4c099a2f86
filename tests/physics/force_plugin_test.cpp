// A force term from a plugin, built by the DEM module through the registry like a built-in one:
// the example plugin physics/examples/electrostatic_repulsion.cpp against its analytic law
// F = F_R exp(-h/lambda) (Mari et al. 2014), its time scale and its stress.
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "thicket/framework/parameter_binding.hpp"
#include "thicket/framework/plugin_loader.hpp"
#include "thicket/physics/dem_scene.hpp"
#include "thicket/physics/force_term_registry.hpp"

#include "scene_fixture.hpp"

namespace thicket::physics {
namespace {

const std::string plugin_path = std::string(THICKET_BINARY_DIR) + "/tests/plugin_fixtures/example_repulsion.so";

class ForcePlugin : public SceneFixture {
 protected:
  ForcePlugin() { libraries_.load(plugin_path, registry_); }

  // Two spheres of diameters 1 and `second` on the x axis, gap h between their surfaces, at rest.
  std::string two_spheres(double gap, double second = 1.0, const std::string& forces = "repulsion: {force: 2.0}") {
    const double x_j = 3.0 + 0.5 + 0.5 * second + gap;
    return "plugins: [" + plugin_path + "]\nbox: {size: [10, 10, 10]}\nflow: {shear_rate: 0}\nrun: {steps: 1}\n"
           "particles:\n  explicit:\n    - {position: [3, 5, 5], diameter: 1}\n    - {position: [" +
           std::to_string(x_j) + ", 5, 5], diameter: " + std::to_string(second) + "}\nforces: {" + forces + "}\n";
  }

  PluginLibraries libraries_;  // declared before the modules the tests make, so it outlives them
};

TEST_F(ForcePlugin, TheForceAgainstTheGapIsTheScreenedRepulsion) {
  // F_R = 2, lambda = 0.05 (the default), cut at 7 lambda = 0.35. The initial evaluation of the
  // module gives the force of the positions as placed: F_0 = -f(h) x_hat on the left sphere.
  const double force = 2.0;
  const double lambda = 0.05;
  for (const double gap : {0.0, 1e-3, 0.02, 0.05, 0.1, 0.2, 0.34}) {
    auto module = make_dem_module(scene(two_spheres(gap)), registry_);
    const double expected = force * std::exp(-gap / lambda);
    const Vec3& on_left = module->particles().force[0];
    const Vec3& on_right = module->particles().force[1];
    // The gap is placed through std::to_string (6 decimals) and |r| - a_i - a_j loses ~1e-16
    // of |r| = 1 + h: the exponent is off by at most 1e-6/lambda, a relative 2e-5.
    EXPECT_NEAR(on_left.x(), -expected, 2e-5 * expected) << "gap " << gap;
    EXPECT_EQ(on_right.x(), -on_left.x()) << "gap " << gap;  // F_j = -F_i exactly
    EXPECT_EQ(on_left.y(), 0.0);
    EXPECT_EQ(on_left.z(), 0.0);
  }
}

TEST_F(ForcePlugin, TouchingSpheresFeelTheForceAtContactAndNothingBeyondTheCutoff) {
  auto touching = make_dem_module(scene(two_spheres(-0.01)), registry_);
  EXPECT_DOUBLE_EQ(touching->particles().force[0].x(), -2.0);
  auto beyond = make_dem_module(scene(two_spheres(0.36)), registry_);  // cut-off 0.35
  EXPECT_EQ(beyond->particles().force[0].x(), 0.0);
  auto shorter = make_dem_module(scene(two_spheres(0.1, 1.0, "repulsion: {force: 2.0, cutoff: 1.0}")), registry_);
  EXPECT_EQ(shorter->particles().force[0].x(), 0.0);  // 0.1 > 1 lambda
}

TEST_F(ForcePlugin, UnequalSpheresUseTheSurfaceGap) {
  auto module = make_dem_module(scene(two_spheres(0.03, 1.4)), registry_);
  EXPECT_NEAR(module->particles().force[0].x(), -2.0 * std::exp(-0.03 / 0.05), 4e-5);
}

TEST_F(ForcePlugin, ItsStressIsAPartUnderItsName) {
  const double gap = 0.05;
  auto module = make_dem_module(scene(two_spheres(gap)), registry_);
  const SnapshotView& view = module->snapshot(Need::stress);
  ASSERT_EQ(view.stress().other_terms.size(), 1u);
  EXPECT_EQ(view.stress().other_terms[0].first, "repulsion");
  // sigma = (1/V) sym(r_ij (x) F_i): r = (1 + h) x_hat, F_i = -f x_hat, V = 1000.
  const double f = 2.0 * std::exp(-gap / 0.05);
  EXPECT_NEAR(view.stress().other_terms[0].second(0, 0), -(1.0 + gap) * f / 1000.0, 1e-9);
  EXPECT_NEAR(view.stress().total()(0, 0), -(1.0 + gap) * f / 1000.0, 1e-9);
}

TEST_F(ForcePlugin, ItsTimeScaleSetsTheAutomaticStep) {
  // Alone, the repulsion's oscillation time pi sqrt(m_eff lambda/F_R) sets the step: t/50.
  auto module = make_dem_module(scene(two_spheres(0.1)), registry_);
  const double mass = std::numbers::pi / 6.0;  // d = 1, density 1
  const double time = std::numbers::pi * std::sqrt(0.5 * mass * 0.05 / 2.0);
  EXPECT_DOUBLE_EQ(module->timestep(), time / 50.0);
}

TEST_F(ForcePlugin, ItsParametersAreValidatedAtTheirKeys) {
  EXPECT_EQ(error_key(two_spheres(0.1, 1.0, "repulsion: {force: -1}")), "forces.repulsion.force");
  EXPECT_EQ(error_key(two_spheres(0.1, 1.0, "repulsion: {screening: 1}")), "forces.repulsion.screening");
}

// A one-body force (no neighbours): a uniform body force F = m g along x, registered in
// process exactly as a plugin registers its term.
class BodyForce final : public ForceTerm {
 public:
  explicit BodyForce(double acceleration) : acceleration_(acceleration) {}
  [[nodiscard]] std::string_view name() const override { return "body_force"; }
  [[nodiscard]] std::optional<double> pair_reach() const override { return std::nullopt; }
  void add_forces(const ForceContext&, ParticleSystem& particles) override {
    for (std::size_t k = 0; k < particles.size(); ++k) particles.force[k].x() += particles.mass[k] * acceleration_;
  }
  void add_stress(const ForceContext&, const ParticleSystem&, StressParts&) const override {}

 private:
  double acceleration_;
};

struct BodyForceParameters {
  double acceleration = 0.5;
};

class OneBodyTerm : public SceneFixture {
 protected:
  OneBodyTerm() {
    ParameterBinding<BodyForceParameters> binding("body_force", "m g along x");
    binding.real(&BodyForceParameters::acceleration, "acceleration", "g");
    add_force_term(registry_, {"body_force", "m g along x", binding.schema()},
                   [binding](const Settings& parameters, ForceTermSetup&) {
                     return std::make_unique<BodyForce>(binding.read(parameters).acceleration);
                   });
  }
};

TEST_F(OneBodyTerm, IsBuiltThroughTheRegistryWithItsDefaultAndNeedsNoNeighbours) {
  const std::string spheres =
      "box: {size: [10, 10, 10]}\nflow: {shear_rate: 0}\nrun: {steps: 1}\nparticles:\n  explicit:\n"
      "    - {position: [3, 5, 5], diameter: 1}\n    - {position: [6, 5, 5], diameter: 1.4}\n";
  auto module = make_dem_module(scene(spheres + "forces: {body_force: {}}\n"), registry_);
  EXPECT_EQ(module->neighbour_list(), nullptr);  // no pair term: no list
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_DOUBLE_EQ(module->particles().force[k].x(), 0.5 * module->particles().mass[k]);  // the struct's default
  }
  auto stronger = make_dem_module(scene(spheres + "forces: {body_force: {acceleration: 2}, drag: {}}\n"), registry_);
  // With drag at rest in no flow the only force is m g (drag is zero for v = 0).
  EXPECT_DOUBLE_EQ(stronger->particles().force[1].x(), 2.0 * stronger->particles().mass[1]);
  // A term that keeps no checkpoints (the default) says so: the run then writes none.
  EXPECT_NE(stronger->not_resumable_because().find("'body_force' keeps no checkpoints"), std::string::npos);
}

TEST_F(ForcePlugin, ATermWithoutMemoryLetsTheRunKeepCheckpoints) {
  auto module = make_dem_module(scene(two_spheres(0.1)), registry_);
  EXPECT_EQ(module->not_resumable_because(), "");
}

TEST(ForceTermRegistry, ATermDeclaredWithoutAFactoryIsRefusedWhereTheSceneNamesIt) {
  Registry registry;
  register_components(registry);
  registry.add_force_term({"schema_only", "declared, not buildable", nullptr});
  const SettingsBuilder builder("scene.yaml", ::testing::TempDir());
  const Settings settings = builder.build(
      YAML::Load("box: {size: [5, 5, 5]}\nrun: {steps: 1}\nparticles: {explicit: [{position: [1, 1, 1], diameter: 1}]}\n"
                 "forces: {schema_only: {}}\n"),
      scene_schema(registry));
  try {
    (void)make_dem_module(settings, registry);
    FAIL() << "built a term without a factory";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.key_path(), "forces.schema_only");
  }
}

TEST(ForceTermRegistry, NamesOfTheStressPartsAreNotTermNames) {
  Registry registry;
  const auto nothing = [](const Settings&, ForceTermSetup&) -> std::unique_ptr<ForceTerm> { return nullptr; };
  EXPECT_THROW(add_force_term(registry, {"total", "", nullptr}, nothing), std::invalid_argument);
  EXPECT_THROW(add_force_term(registry, {"kinetic", "", nullptr}, nothing), std::invalid_argument);
  EXPECT_NO_THROW(add_force_term(registry, {"van_der_waals", "", nullptr}, nothing));
  EXPECT_THROW(add_force_term(registry, {"van_der_waals", "", nullptr}, nothing), std::invalid_argument);
}

}  // namespace
}  // namespace thicket::physics
