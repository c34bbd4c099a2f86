// The `forces.lubrication` scene keys and the time step they bring, as a user's YAML reaches them.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/physics/components.hpp"
#include "thicket/physics/dem_scene.hpp"

#include "scene_fixture.hpp"

namespace thicket::physics {
namespace {

class LubricationScene : public SceneFixture {
 protected:
  static std::string fact(const DemModule& module, const std::string& key) {
    for (const auto& [name, value] : module.facts()) {
      if (name == key) return value;
    }
    return "";
  }
};

// 40 spheres of d = 1 and 1.4 at rho = 1 with contacts, drag and lubrication: the viscous time
// of two small spheres, tau_v = (m_s/2)/(1.5 pi eta a^2/(1e-3 a)) with a = 1/2, is
// (pi/12)/(1500 pi/2) = 1/9000 = 1.1e-4, so 0.1 tau_v = 1.1e-5 is below t_c/50 = 3.2e-4 and
// 0.1 tau_drag = 5.6e-3.
const std::string base = "run: {steps: 10}\nseed: 2\nparticles: {count: 40, diameters: [1, 1.4]}\n"
                         "volume_fraction: 0.2\nflow: {shear_rate: 1}\n";
const double small_pair_viscous_time = 1.0 / 9000.0;

TEST_F(LubricationScene, AutoStepFollowsTheViscousTimeAndTheFactsSaySo) {
  const auto module =
      make_dem_module(scene(base + "forces: {contact: {stiffness: 1e4}, drag: {}, lubrication: {}}\n"));
  EXPECT_NEAR(module->timestep(), 0.1 * small_pair_viscous_time, 1e-18);
  EXPECT_NE(fact(*module, "timestep_rule").find("viscous time"), std::string::npos) << fact(*module, "timestep_rule");
  EXPECT_NE(fact(*module, "lubrication_time").find("d = 1 with d = 1"), std::string::npos)
      << fact(*module, "lubrication_time");
  EXPECT_NE(fact(*module, "fluid_stress").find("stresslet"), std::string::npos);
  // The neighbour list reaches gap_max a_max = 0.05 * 0.7 beyond contact.
  ASSERT_NE(module->neighbour_list(), nullptr);
  EXPECT_DOUBLE_EQ(module->neighbour_list()->reach(), 0.05 * 0.7);
  module->advance(10);
}

TEST_F(LubricationScene, FullModelAndGapsAreReadFromTheScene) {
  const auto module = make_dem_module(
      scene(base + "forces: {lubrication: {model: full, gap_min: 0.01, gap_max: 0.1}}\n"));
  // tau_v at gap_min = 0.01 with the log term X = 6 pi a (9/40) ln(100).
  const double a = 0.5;
  const double resistance = 1.5 * std::numbers::pi * a * a / (0.01 * a) + 6 * std::numbers::pi * a * 9.0 / 40.0 * std::log(100.0);
  const double tau = (std::numbers::pi / 12.0) / resistance;
  EXPECT_NEAR(module->timestep(), 0.1 * tau, 1e-15);
  EXPECT_DOUBLE_EQ(module->neighbour_list()->reach(), 0.1 * 0.7);
  EXPECT_NE(fact(*module, "force_terms").find("lubrication"), std::string::npos);
}

TEST_F(LubricationScene, AFixedStepAboveTheViscousTimeIsRefusedNamingTheLimitUnlessAllowed) {
  const std::string forces = "forces: {contact: {stiffness: 1e4}, lubrication: {}}\n";
  // 1e-4 is below the contact limit t_c/10 = 1.6e-3 but above tau_v/2 = 5.6e-5 (tau_v = 1.1e-4).
  EXPECT_EQ(error_key(base + forces + "integrator: {timestep: 1.0e-4}\n"), "integrator.timestep");
  EXPECT_NE(last_message_.find("viscous time"), std::string::npos) << last_message_;
  EXPECT_NE(last_message_.find("5.55556e-05"), std::string::npos) << last_message_;
  EXPECT_NE(last_message_.find("allow_unstable"), std::string::npos) << last_message_;
  EXPECT_EQ(error_key(base + forces + "integrator: {timestep: 5.0e-5}\n"), "");
  EXPECT_EQ(error_key(base + forces + "integrator: {timestep: 1.0e-4, allow_unstable: true}\n"), "");
}

TEST_F(LubricationScene, BadGapsAndModelsPointAtTheirKeys) {
  EXPECT_EQ(error_key(base + "forces: {lubrication: {gap_min: 0.05, gap_max: 0.05}}\n"), "forces.lubrication.gap_min");
  EXPECT_NE(last_message_.find("gap_min < gap_max"), std::string::npos) << last_message_;
  EXPECT_EQ(error_key(base + "forces: {lubrication: {gap_min: 0.1}}\n"), "forces.lubrication.gap_min");
  EXPECT_EQ(error_key(base + "forces: {lubrication: {gap_min: 0}}\n"), "forces.lubrication.gap_min");
  EXPECT_EQ(error_key(base + "forces: {lubrication: {gap_max: 2}}\n"), "forces.lubrication.gap_max");
  EXPECT_EQ(error_key(base + "forces: {lubrication: {model: tangential}}\n"), "forces.lubrication.model");
}

TEST_F(LubricationScene, ASceneWithoutLubricationHasNoLubricationReachOrScale) {
  const auto module = make_dem_module(scene(base + "forces: {contact: {}, drag: {}}\n"));
  ASSERT_NE(module->neighbour_list(), nullptr);
  EXPECT_EQ(module->neighbour_list()->reach(), 0.0);
  EXPECT_EQ(fact(*module, "lubrication_time"), "");
}

}  // namespace
}  // namespace thicket::physics
