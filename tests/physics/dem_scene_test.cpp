// The scene keys, their cross checks and the factory, as a user's YAML reaches them.
#include "thicket/physics/dem_scene.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <numbers>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/hdf5_output.hpp"
#include "thicket/framework/memory_sink.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/physics/components.hpp"
#include "thicket/physics/contact_force.hpp"
#include "thicket/physics/compression_packer.hpp"

#include "scene_fixture.hpp"

namespace thicket::physics {
namespace {

class DemScene : public SceneFixture {
};

const std::string run = "run: {steps: 10}\n";

TEST_F(DemScene, QuickstartLikeSceneBuildsTheReferenceMix) {
  const Settings settings = scene(run + R"(
seed: 3
particles: {count: 1872}
volume_fraction: 0.3
flow: {shear_rate: 1.0, stokes_number: 0.1}
forces: {contact: {stiffness: 1.0e4}, drag: {}}
)");
  const auto module = make_dem_module(settings);
  ASSERT_EQ(module->particle_count(), 1872u);
  std::size_t small = 0;
  for (const std::uint8_t s : module->particles().species) small += s == 0;
  EXPECT_EQ(small, 1372u);
  // St = rho gdot d^2 / eta: rho = 0.1, so the small sphere's mass is 0.1 pi / 6.
  EXPECT_NEAR(*std::min_element(module->particles().mass.begin(), module->particles().mass.end()),
              0.1 * std::numbers::pi / 6.0, 1e-15);
  // auto: t_c / 50 with m_eff = m_s / 2 (smaller than 0.1 tau_drag here).
  const double t_c = std::numbers::pi * std::sqrt(0.05 * std::numbers::pi / 6.0 / 1e4);
  EXPECT_NEAR(module->timestep(), t_c / 50.0, 1e-15);
  bool reports_timestep = false;
  for (const auto& [key, value] : module->facts()) reports_timestep = reports_timestep || key == "timestep";
  EXPECT_TRUE(reports_timestep);
  module->advance(10);
  EXPECT_EQ(module->clock().step, 10);
}

TEST_F(DemScene, DenseCountsAreGrownAndStartWithinTheOverlapTolerance) {
  const auto module = make_dem_module(scene(run + "seed: 2\nparticles: {count: 150}\nvolume_fraction: 0.55\n"
                                                  "forces: {contact: {}, drag: {}}\n"));
  const SnapshotView& view = module->snapshot(Need::contacts);
  double worst = 0.0;
  for (const ContactRecord& c : view.contacts()) {
    worst = std::max(worst, c.overlap / (2.0 * std::min(view.radii()[c.i], view.radii()[c.j])));
  }
  EXPECT_LE(worst, CompressionPacker::tolerance);
  double solid = 0.0;
  for (const double a : view.radii()) solid += 4.0 / 3.0 * std::numbers::pi * a * a * a;
  EXPECT_NEAR(solid / view.box.volume(), 0.55, 1e-12);
}

TEST_F(DemScene, CrossKeyMistakesPointAtTheKey) {
  EXPECT_EQ(error_key(run + "particles: {count: 100}\n"), "volume_fraction");
  EXPECT_EQ(error_key(run + "particles: {count: 100}\nvolume_fraction: 0.7\n"), "volume_fraction");
  EXPECT_NE(last_message_.find("0.65"), std::string::npos) << last_message_;
  EXPECT_EQ(error_key(run + "particles: {count: 100, density: 2}\nvolume_fraction: 0.3\nflow: {stokes_number: 0.1}\n"),
            "flow.stokes_number");
  EXPECT_EQ(error_key(run + "particles: {count: 100}\nvolume_fraction: 0.3\nflow: {shear_rate: 0, stokes_number: 0.1}\n"),
            "flow.stokes_number");
  EXPECT_EQ(error_key(run + "particles: {count: 100, diameters: [1, 1.4], volume_ratio: [1]}\nvolume_fraction: 0.3\n"),
            "particles.volume_ratio");
  EXPECT_EQ(error_key(run + "particles: {count: 100}\nvolume_fraction: 0.3\nbox: {size: [10, 10, 10]}\n"), "box");
  EXPECT_EQ(error_key(run + "particles: {explicit: [{position: [1, 1, 1], diameter: 1}]}\n"), "particles.explicit");
  EXPECT_EQ(error_key(run + "particles: {explicit: [{position: [1, 1, 1], diameter: 1}], diameters: [1]}\n"
                            "box: {size: [5, 5, 5]}\n"),
            "particles.diameters");
  EXPECT_EQ(error_key(run + "particles: {explicit: [{position: [1, 1, 1], diameter: 1},"
                            " {position: [1, 6, 1], diameter: 1}]}\nbox: {size: [5, 5, 5]}\n"),
            "particles.explicit[1].position");
  EXPECT_EQ(error_key(run + "particles: {explicit: [{position: [1, 1, 1], diameter: 1}]}\nbox: {size: [2.2, 5, 5]}\n"
                            "forces: {contact: {}}\n"),
            "box.size");
  EXPECT_EQ(error_key(run + "particles: {from: missing.h5}\n"), "particles.from");
}

TEST_F(DemScene, StrainWithoutFlowIsRefusedAtTheKeyThatAsksForIt) {
  // The DEM owns flow.shear_rate, so its scene check (not the framework) refuses what needs
  // strain when there is none.
  struct Idle final : Observer {
    [[nodiscard]] Needs needs() const override { return Needs(); }
    void observe(const SnapshotView& snapshot, Sink& sink) override { (void)snapshot; (void)sink; }
  };
  registry_.add_observer({"rheology", "a stand-in", nullptr}, [](const Settings&) { return std::make_unique<Idle>(); });
  const std::string still = "particles: {count: 100}\nvolume_fraction: 0.3\nflow: {shear_rate: 0}\n";
  EXPECT_EQ(error_key("run: {strain: 1}\n" + still), "run.strain");
  EXPECT_NE(last_message_.find("expected run.steps when flow.shear_rate is 0 (no strain accumulates), got run.strain"),
            std::string::npos)
      << last_message_;
  EXPECT_EQ(error_key(run + still + "observers: [{type: rheology, every: {strain: 0.1}}]\n"), "observers[0].every.strain");
  EXPECT_EQ(error_key(run + still + "observers: [{type: rheology, at: {strains: [0.1]}}]\n"), "observers[0].at");
  EXPECT_EQ(error_key(run + still + "observers: [{type: rheology, every: {steps: 2}, after: {strain: 0.1}}]\n"),
            "observers[0].after.strain");
  EXPECT_EQ(error_key(run + still + "observers: [{type: rheology, every: {steps: 2}}]\n"), "");
  EXPECT_EQ(error_key("run: {strain: 0.1}\nparticles: {count: 100}\nvolume_fraction: 0.3\n"), "");
}

TEST_F(DemScene, AMixThatRoundsASpeciesToNoSphereOrOverflowsIsRefusedAtItsKey) {
  // 500 spheres at equal volumes of d = 1 and 10: the large species gets 500 / 1001 of a sphere,
  // rounded to none; the scene would run monodisperse while saying bidisperse.
  const std::string phi = "volume_fraction: 0.3\n";
  EXPECT_EQ(error_key(run + phi + "particles: {count: 500, diameters: [1, 10]}\n"), "particles.count");
  EXPECT_NE(last_message_.find("at least one sphere of each diameter"), std::string::npos) << last_message_;
  EXPECT_NE(last_message_.find("d = 10 gets"), std::string::npos) << last_message_;
  EXPECT_NE(last_message_.find("got 500 (0 spheres of d = 10)"), std::string::npos) << last_message_;
  // The count it names is enough for the mix (whether that cube can be packed is the packer's
  // question, asked after the checks).
  const auto needed = last_message_.substr(last_message_.find("at least ", last_message_.find("raise count")) + 9);
  EXPECT_NO_THROW((void)scene(run + phi + "particles: {count: " + std::to_string(std::stoll(needed)) +
                              ", diameters: [1, 10]}\n"))
      << last_message_;
  // A volume ratio so large that share / d^3 overflowed: refused at volume_ratio, not split 50:50.
  for (const char* ratios : {"[1.0e307, 1]", "[1, 1.0e307]", "[1.0e308, 1.0e-308]"}) {
    EXPECT_EQ(error_key(run + phi + "particles: {count: 200, volume_ratio: " + ratios + "}\n"),
              "particles.volume_ratio")
        << ratios;
    EXPECT_NE(last_message_.find("0 spheres of d = "), std::string::npos) << last_message_;
  }
  // A diameter whose volume is not a normal number (it made the counts NaN), and more spheres
  // than the 32-bit particle indices hold.
  for (const char* diameters : {"[1.0e-320, 1.4]", "[1.0e-320]", "[1, 1.0e200]"}) {
    EXPECT_EQ(error_key(run + phi + "particles: {count: 100, diameters: " + diameters + "}\n"), "particles.diameters")
        << diameters;
    EXPECT_NE(last_message_.find("finite, nonzero"), std::string::npos) << last_message_;
  }
  EXPECT_EQ(error_key(run + phi + "particles: {count: 100000000000}\n"), "particles.count");
}

TEST_F(DemScene, AutoStiffnessStartsAtItsInitialValueAndChecksItsKeys) {
  const std::string base = run + "particles: {count: 50}\nvolume_fraction: 0.2\n";
  const std::string contact = "forces: {contact: {stiffness: auto, auto_stiffness: {overlap: 1.0e-3, initial: 3.0e4}}}\n";
  // No observers: nothing averages, so k_n may adapt for the whole run.
  const auto module = make_dem_module(scene(base + contact));
  ASSERT_NE(module->stiffness_rule(), nullptr);
  EXPECT_DOUBLE_EQ(module->stiffness_rule()->stiffness(), 3e4);
  EXPECT_TRUE(std::isinf(module->stiffness_rule()->settings().until_strain));
  // The auto step is t_c/50 at the initial k_n (rho = 1: m_eff = pi/12).
  EXPECT_NEAR(module->timestep(), std::numbers::pi * std::sqrt(std::numbers::pi / 12.0 / 3e4) / 50.0, 1e-15);
  EXPECT_EQ(error_key(base + contact + "integrator: {timestep: 1.0e-4}\n"), "integrator.timestep");
  EXPECT_EQ(error_key(base + "forces: {contact: {stiffness: auto, auto_stiffness: {overlap: 1.0e-3, initial: 10}}}\n"),
            "forces.contact.auto_stiffness.initial");
  EXPECT_EQ(error_key(base + "forces: {contact: {stiffness: auto, auto_stiffness: {overlap: 0.2}}}\n"),
            "forces.contact.auto_stiffness.overlap");
}

TEST_F(DemScene, ARestitutionIsADampingRatioAndNotBesideADampingCoefficient) {
  const std::string base = run + "particles: {count: 50}\nvolume_fraction: 0.2\n";
  const auto module = make_dem_module(scene(base + "forces: {contact: {stiffness: 1.0e4, restitution: 0.0}}\n"));
  bool dashpot = false;
  for (const auto& [key, value] : module->facts()) dashpot = dashpot || key == "dashpot_time";
  EXPECT_TRUE(dashpot);
  // zeta = 1: the dashpot time sqrt(m_eff/k)/2 (m_eff = pi/12) sets the step, 0.1 of it.
  EXPECT_NEAR(module->timestep(), 0.1 * std::sqrt(std::numbers::pi / 12.0 / 1e4) / 2.0, 1e-15);
  EXPECT_EQ(error_key(base + "forces: {contact: {restitution: 0.5, damping: 3}}\n"), "forces.contact.restitution");
  EXPECT_EQ(error_key(base + "forces: {contact: {restitution: 1.0}}\n"), "forces.contact.restitution");
}

TEST_F(DemScene, ADampingPerMassIsLammpsGammaNAndNotBesideAnotherDashpot) {
  const std::string base = run + "particles: {count: 50}\nvolume_fraction: 0.2\n";
  const auto module = make_dem_module(scene(base + "forces: {contact: {stiffness: 1.0e4, damping_per_mass: 1000}}\n"));
  std::string dashpot;
  for (const auto& [key, value] : module->facts()) {
    if (key == "dashpot_time") dashpot = value;
  }
  EXPECT_NE(dashpot.find("1/damping_per_mass"), std::string::npos) << dashpot;
  // The dashpot time m_eff/(g m_eff) = 1/g = 1e-3 sets the step, 0.1 of it (t_c/50 is 3.2e-4).
  EXPECT_NEAR(module->timestep(), 0.1 / 1000.0, 1e-15);
  EXPECT_EQ(error_key(base + "forces: {contact: {damping_per_mass: 10, damping: 3}}\n"),
            "forces.contact.damping_per_mass");
  EXPECT_NE(last_message_.find("not both"), std::string::npos) << last_message_;
  EXPECT_EQ(error_key(base + "forces: {contact: {damping_per_mass: 10, restitution: 0.5}}\n"),
            "forces.contact.damping_per_mass");
  EXPECT_NE(last_message_.find("not both"), std::string::npos) << last_message_;
  EXPECT_EQ(error_key(base + "forces: {contact: {damping_per_mass: -1}}\n"), "forces.contact.damping_per_mass");
  // A zero coefficient beside it is no second dashpot, as beside restitution.
  EXPECT_EQ(error_key(base + "forces: {contact: {damping_per_mass: 10, damping: 0}}\n"), "");
}

TEST_F(DemScene, TwoExplicitSpheresReboundWithTheAskedRestitutionHoweverTheDashpotIsGiven) {
  // A sphere d = 1 against one of d = 1.4 (rho 1), head on at 0.1 each. The dashpot of e = 0.5
  // for this pair given the three ways: restitution; damping_per_mass g = 2 zeta sqrt(k_n/m_eff);
  // damping gamma_n = 2 zeta sqrt(m_eff k_n), zeta = -ln e/sqrt(pi^2 + ln^2 e). dt = 2e-5 is
  // about t_c/1000 of this pair, so e is within omega dt = 3.2e-3 (ContactForce's collision
  // tests: the dashpot's first and last step, an O(zeta omega dt) error).
  const double e = 0.5;
  const double k = 1e4;
  const double m_1 = std::numbers::pi / 6.0;
  const double m_2 = m_1 * 1.4 * 1.4 * 1.4;
  const double m_eff = m_1 * m_2 / (m_1 + m_2);
  const double zeta = damping_ratio_of_restitution(e);
  const double dt = 2e-5;
  const double omega_dt = std::sqrt(k / m_eff) * dt;
  const auto text = [](double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
  };
  for (const std::string& dashpot : {"restitution: " + text(e),
                                     "damping_per_mass: " + text(2.0 * zeta * std::sqrt(k / m_eff)),
                                     "damping: " + text(2.0 * zeta * std::sqrt(m_eff * k))}) {
    const auto module = make_dem_module(scene(run + R"(
box: {size: [10, 10, 10]}
flow: {shear_rate: 0}
particles:
  explicit:
    - {position: [4, 5, 5], diameter: 1, velocity: [0.1, 0, 0]}
    - {position: [5.201, 5, 5], diameter: 1.4, velocity: [-0.1, 0, 0]}
integrator: {timestep: )" + text(dt) + "}\nforces: {contact: {stiffness: " + text(k) + ", " + dashpot + "}}\n"));
    bool touched = false;
    for (int s = 0; s < 100000; ++s) {
      module->advance(1);
      const bool touching = !module->snapshot(Need::contacts).contacts().empty();
      touched = touched || touching;
      if (touched && !touching) break;
    }
    ASSERT_TRUE(touched) << dashpot;
    const std::vector<Vec3>& v = module->particles().velocity;
    const double measured = (v[1].x() - v[0].x()) / 0.2;
    EXPECT_NEAR(measured, e, omega_dt) << dashpot;
  }
}

TEST_F(DemScene, CompressionPacksAtItsStartAndEndsAtTheVolumeFraction) {
  const std::string scene_text = "run: {strain: 1.0}\nparticles: {count: 60}\nvolume_fraction: 0.5\n"
                                 "compression: {start: 0.3, rate: 1.0}\nforces: {contact: {}}\n";
  const auto module = make_dem_module(scene(scene_text));
  EXPECT_NEAR(module->volume_fraction(), 0.3, 1e-12);
  while (module->clock().strain < 0.25) module->advance(1);
  EXPECT_NEAR(module->volume_fraction(), 0.5, 1e-12);
  // Beyond the packing's limit only with a compression; explicit particles cannot have one.
  EXPECT_EQ(error_key(run + "particles: {count: 60}\nvolume_fraction: 0.7\n"), "volume_fraction");
  EXPECT_EQ(error_key("run: {strain: 2.0}\nparticles: {count: 60}\nvolume_fraction: 0.66\n"
                      "compression: {start: 0.3, rate: 1.0}\n"),
            "");
  EXPECT_EQ(error_key("run: {strain: 0.1}\nparticles: {count: 60}\nvolume_fraction: 0.5\n"
                      "compression: {start: 0.3, rate: 1.0}\n"),
            "run.strain");
  EXPECT_EQ(error_key("run: {strain: 1.0}\nparticles: {count: 60}\nvolume_fraction: 0.5\ncompression: {rate: 1.0}\n"),
            "compression.start");
  EXPECT_EQ(error_key(run + "particles: {explicit: [{position: [1, 1, 1], diameter: 1}]}\nbox: {size: [5, 5, 5]}\n"
                            "volume_fraction: 0.5\ncompression: {rate: 1.0}\n"),
            "compression");
}

TEST_F(DemScene, AFixedStepAboveTheStabilityLimitIsRefusedUnlessAllowed) {
  const std::string base = run + "particles: {count: 50}\nvolume_fraction: 0.2\nforces: {contact: {stiffness: 1e4}}\n";
  // t_c = pi sqrt(m_eff / k) = 0.016 with rho = 1: the limit t_c/10 = 1.6e-3.
  EXPECT_EQ(error_key(base + "integrator: {timestep: 0.01}\n"), "integrator.timestep");
  EXPECT_NE(last_message_.find("allow_unstable"), std::string::npos) << last_message_;
  EXPECT_EQ(error_key(base + "integrator: {timestep: 0.001}\n"), "");
  EXPECT_EQ(error_key(base + "integrator: {timestep: 0.01, allow_unstable: true}\n"), "");
}

TEST_F(DemScene, AutoSafetyMayGrowTheStepUpToTheStabilityLimit) {
  // Contacts only: auto = safety t_c/50, limit t_c/10, so safety may go up to 5 and no further.
  const std::string base = run + "particles: {count: 50}\nvolume_fraction: 0.2\nforces: {contact: {stiffness: 1e4}}\n";
  EXPECT_EQ(error_key(base + "integrator: {safety: 5}\n"), "");
  EXPECT_EQ(error_key(base + "integrator: {safety: 5.5}\n"), "integrator.safety");
  EXPECT_NE(last_message_.find("safety <= 5"), std::string::npos) << last_message_;
  EXPECT_NE(last_message_.find("contact time"), std::string::npos) << last_message_;
}

TEST_F(DemScene, ExplicitParticlesKeepTheirPlacesAndVelocities) {
  const auto module = make_dem_module(scene(run + R"(
particles:
  explicit:
    - {position: [1, 2, 3], diameter: 1}
    - {position: [4, 2, 3], diameter: 1.4, velocity: [0.5, 0, 0]}
box: {size: [6, 6, 6]}
flow: {shear_rate: 0}
forces: {contact: {}}
)"));
  ASSERT_EQ(module->particle_count(), 2u);
  EXPECT_EQ(module->particles().position[1], Vec3(4, 2, 3));
  EXPECT_EQ(module->particles().velocity[1], Vec3(0.5, 0, 0));
  EXPECT_EQ(module->particles().species[1], 1);
}

TEST_F(DemScene, AnInitialStateBeyondTheBlowUpBoundsIsAConfigError) {
  // Two explicit spheres overlapping by 20% of a diameter, beyond the 10% bound.
  EXPECT_EQ(error_key(run + "particles: {explicit: [{position: [2, 2, 2], diameter: 1},"
                            " {position: [2.8, 2, 2], diameter: 1}]}\nbox: {size: [5, 5, 5]}\n"
                            "forces: {contact: {}}\n"),
            "particles");
  EXPECT_NE(last_message_.find("step 0"), std::string::npos) << last_message_;
}

TEST_F(DemScene, ABoxTooSmallForThePeriodicPairForcesSaysWhatToChange) {
  // Two packed spheres (d = 1, 1.4) at phi = 0.07: a cube of side 3.04, below twice the
  // neighbour cutoff 2 (1.4 + 0.15) = 3.1 of the contact term.
  EXPECT_EQ(error_key(run + "particles: {count: 2}\nvolume_fraction: 0.07\nforces: {contact: {}}\n"),
            "particles.count");
  EXPECT_NE(last_message_.find("at least 3.1 wide"), std::string::npos) << last_message_;
  EXPECT_NE(last_message_.find("more particles or a lower volume_fraction"), std::string::npos) << last_message_;
  EXPECT_EQ(error_key(run + "particles: {explicit: [{position: [1, 1, 1], diameter: 1}]}\nbox: {size: [2.2, 5, 5]}\n"
                            "forces: {contact: {}}\n"),
            "box.size");
  EXPECT_NE(last_message_.find("a larger box.size"), std::string::npos) << last_message_;
}

TEST_F(DemScene, ASceneWithoutPairTermsBuildsNoNeighbourList) {
  const auto module = make_dem_module(scene(run + "particles: {count: 30}\nvolume_fraction: 0.2\nforces: {drag: {}}\n"));
  EXPECT_EQ(module->neighbour_list(), nullptr);
  const auto with_contacts =
      make_dem_module(scene(run + "particles: {count: 30}\nvolume_fraction: 0.2\nforces: {contact: {}}\n"));
  EXPECT_NE(with_contacts->neighbour_list(), nullptr);
}

TEST_F(DemScene, RestartContinuesFromTheFinalState) {
  const std::string yaml = run + "seed: 9\nparticles: {count: 60}\nvolume_fraction: 0.25\n"
                                 "forces: {contact: {}, drag: {}}\n";
  auto first = make_dem_module(scene(yaml));
  first->advance(50);
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "physics_restart_test.h5").string();
  {
    Hdf5Output output(path, Hdf5Output::Mode::overwrite);
    first->write_state(output.root().group("final"));
    output.flush();
  }
  auto second = make_dem_module(scene(run + "particles: {from: " + path + "}\nforces: {contact: {}, drag: {}}\n"));
  ASSERT_EQ(second->particle_count(), first->particle_count());
  const ParticleSystem restarted = second->wrapped_particles();
  const ParticleSystem original = first->wrapped_particles();
  for (std::size_t k = 0; k < first->particle_count(); ++k) {
    EXPECT_EQ(restarted.id[k], original.id[k]);
    EXPECT_EQ(restarted.position[k], original.position[k]);
    EXPECT_EQ(restarted.velocity[k], original.velocity[k]);
    EXPECT_EQ(restarted.radius[k], original.radius[k]);
  }
  EXPECT_EQ(second->box().offset(), first->box().offset());
  EXPECT_EQ(second->box().size(), first->box().size());
  std::filesystem::remove(path);
}

TEST_F(DemScene, FinalStateHasTheDocumentedLayout) {
  auto module = make_dem_module(scene(run + "particles: {count: 20}\nvolume_fraction: 0.1\nforces: {drag: {}}\n"));
  module->advance(3);
  MemorySink sink;
  module->write_state(sink);
  EXPECT_EQ(sink.dataset("id").shape, (std::vector<std::size_t>{20}));
  EXPECT_EQ(sink.dataset("position").shape, (std::vector<std::size_t>{20, 3}));
  EXPECT_EQ(sink.dataset("velocity").shape, (std::vector<std::size_t>{20, 3}));
  EXPECT_EQ(sink.dataset("angular_velocity").shape, (std::vector<std::size_t>{20, 3}));
  EXPECT_EQ(sink.dataset("diameter").shape, (std::vector<std::size_t>{20}));
  EXPECT_EQ(sink.dataset("box_size").shape, (std::vector<std::size_t>{3}));
  EXPECT_EQ(std::get<std::int64_t>(sink.attribute("step")), 3);
  EXPECT_NEAR(std::get<double>(sink.attribute("time")), 3 * module->timestep(), 1e-18);
  (void)std::get<double>(sink.attribute("shear_offset"));
  (void)std::get<double>(sink.attribute("strain"));
}

}  // namespace
}  // namespace thicket::physics

namespace thicket::physics {
namespace {

// Every accuracy preset must build every kind of scene it may meet: a dry contact scene (the
// step then limited by t_c, safety <= 5), a suspension (limited by tau_v), and one with drag
// only. Each filled key must hold the preset's value, and a written key the scene's.
TEST(AccuracyPreset, EveryChoiceBuildsDryAndWetScenesAndWrittenKeysWin) {
  Registry registry;
  register_components(registry);
  const ScenePreset preset = dem_accuracy_preset();
  ASSERT_EQ(preset.key, "accuracy");
  const std::string folder = ::testing::TempDir();
  const std::vector<std::string> bodies = {
      "forces: {contact: {friction: 0.5}}\n",
      "forces: {contact: {friction: 0.5}, drag: {}, lubrication: {}}\n",
      "forces: {drag: {}}\n",
  };
  for (const PresetChoice& choice : preset.choices) {
    for (const std::string& body : bodies) {
      const std::string file = folder + "/preset_" + choice.name + ".yaml";
      std::ofstream(file) << "accuracy: " << choice.name << "\nrun: {steps: 2}\n"
                          << "particles: {count: 60, density: 0.04}\nvolume_fraction: 0.3\n" << body;
      SCOPED_TRACE(choice.name + ": " + body);
      Scene scene;
      ASSERT_NO_THROW(scene = load_scene(file, {}, registry));
      ASSERT_NO_THROW((void)registry.make_physics(scene.root));
      const YAML::Node resolved = YAML::Load(scene.resolved_yaml);
      for (const PresetValue& value : choice.values) {
        YAML::Node node;
        node.reset(resolved);
        bool present = true;
        std::stringstream path(value.key_path);
        for (std::string part; std::getline(path, part, '.');) {
          const YAML::Node& map = node;
          const YAML::Node child = map[part];
          if (!child) {
            present = false;
            break;
          }
          node.reset(child);
        }
        const bool applies = value.within.empty() || body.find(value.within.substr(value.within.rfind('.') + 1)) !=
                                                         std::string::npos;
        EXPECT_EQ(present, applies) << value.key_path;
        if (!present) continue;
        double number = 0.0;
        if (YAML::convert<double>::decode(YAML::Load(value.value), number)) {
          EXPECT_DOUBLE_EQ(node.as<double>(), number) << value.key_path;
        } else {
          EXPECT_EQ(node.as<std::string>(), value.value) << value.key_path;
        }
      }
    }
  }
  // Written keys win over the preset.
  const std::string file = folder + "/preset_written.yaml";
  std::ofstream(file) << "accuracy: fast\nrun: {steps: 2}\nparticles: {count: 60}\nvolume_fraction: 0.3\n"
                      << "forces: {contact: {stiffness: 12345}}\nintegrator: {safety: 0.5}\n";
  const Scene scene = load_scene(file, {}, registry);
  EXPECT_DOUBLE_EQ(scene.root.section("forces").section("contact").real("stiffness"), 12345.0);
  EXPECT_DOUBLE_EQ(scene.root.section("integrator").real("safety"), 0.5);
}

}  // namespace
}  // namespace thicket::physics
