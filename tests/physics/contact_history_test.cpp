// The tangential springs' memory: keyed by particle ids, carried through neighbour-list
// rebuilds, Lees-Edwards boundary crossings and a restart from /final/.
#include "thicket/physics/contact_history.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <iostream>
#include <yaml-cpp/yaml.h>

#include "test_systems.hpp"
#include "thicket/framework/config_error.hpp"
#include "thicket/framework/hdf5_output.hpp"
#include "thicket/framework/memory_sink.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/physics/components.hpp"
#include "thicket/physics/contact_force.hpp"
#include "thicket/physics/dem_scene.hpp"
#include "thicket/physics/random_insertion_packer.hpp"
#include "thicket/physics/species_mix.hpp"

#include "scene_fixture.hpp"

namespace thicket::physics {
namespace {

constexpr double dt = 1e-3;

ContactParameters with_friction(double mu, double stiffness = 1e4, double damping = 0.0) {
  ContactParameters parameters;
  parameters.stiffness = stiffness;
  parameters.damping = damping;
  parameters.friction = mu;
  return parameters;
}

TEST(ContactHistory, KeysByIdPairInEitherOrientation) {
  // Seen from the other particle the stretch is -s (the force on j is -F_t).
  ContactHistory history;
  const Vec3 s(0.1, -0.2, 0.3);
  history.begin();
  history.keep(9, 4, s);
  history.end();
  ASSERT_EQ(history.springs().size(), 1u);
  EXPECT_EQ(history.springs()[0].id_i, 4u);
  EXPECT_EQ(history.springs()[0].id_j, 9u);
  EXPECT_EQ(history.springs()[0].stretch, -s);
  history.begin();
  EXPECT_EQ(history.find(9, 4), s);
  history.end();  // nothing kept: the spring is forgotten
  EXPECT_TRUE(history.springs().empty());
  history.begin();
  EXPECT_EQ(history.find(9, 4), Vec3::Zero());
  history.end();
}

TEST(ContactHistory, FindsEverySpringInAnyOrderAndMissesTheRest) {
  // Random ids not ascending with anything: every lookup order (cursor hits and misses, binary
  // searches) must give back exactly the stored stretch, and absent pairs give zero.
  std::mt19937_64 engine(3);
  std::vector<TangentialSpring> springs;
  for (std::uint64_t k = 0; k < 200; ++k) {
    const std::uint64_t a = engine() % 1000;
    const std::uint64_t b = a + 1 + engine() % 1000;
    springs.push_back({b, a, Vec3(testing::unit_random(engine), testing::unit_random(engine), 0.5)});
  }
  std::sort(springs.begin(), springs.end(), [](const auto& p, const auto& q) {
    return std::pair(p.id_j, p.id_i) < std::pair(q.id_j, q.id_i);
  });
  springs.erase(std::unique(springs.begin(), springs.end(),
                            [](const auto& p, const auto& q) { return p.id_i == q.id_i && p.id_j == q.id_j; }),
                springs.end());
  ContactHistory history;
  history.restore(springs);
  EXPECT_EQ(history.springs().size(), springs.size());
  EXPECT_TRUE(std::is_sorted(history.springs().begin(), history.springs().end(), [](const auto& p, const auto& q) {
    return std::pair(p.id_i, p.id_j) < std::pair(q.id_i, q.id_j);
  }));
  std::shuffle(springs.begin(), springs.end(), engine);
  history.begin();
  for (const TangentialSpring& spring : springs) {
    EXPECT_EQ(history.find(spring.id_i, spring.id_j), spring.stretch);
    EXPECT_EQ(history.find(5000 + spring.id_i, spring.id_j), Vec3::Zero());
    history.keep(spring.id_j, spring.id_i, -spring.stretch);
  }
  history.end();
  ASSERT_EQ(history.springs().size(), springs.size());
  history.begin();
  for (const TangentialSpring& spring : springs) EXPECT_EQ(history.find(spring.id_j, spring.id_i), -spring.stretch);
  history.end();
}

TEST(ContactHistory, RestoreRefusesInconsistentSprings) {
  ContactHistory history;
  EXPECT_THROW(history.restore(std::vector<TangentialSpring>{{1, 2, Vec3::Zero()}, {2, 1, Vec3::Zero()}}),
               std::invalid_argument);
  EXPECT_THROW(history.restore(std::vector<TangentialSpring>{{3, 3, Vec3::Zero()}}), std::invalid_argument);
  EXPECT_THROW(
      history.restore(std::vector<TangentialSpring>{{1, 2, Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0)}}),
      std::invalid_argument);
}

TEST(ContactHistory, SpringFollowsTheIdsThroughAChangedListAndParticleOrder) {
  // Three spheres with ids not ascending with the index; only 0-1 touch. The pair list is
  // rebuilt in another order and with more pairs, then the particle arrays are reordered: the
  // spring is found by ids every time, so with a fixed geometry and slip it just keeps growing,
  // s = K dt v_t, and the force on each particle (by id) is the same whatever its index.
  std::vector<ParticleSeed> seeds{{7, 1.0, Vec3(5, 5, 5), Vec3(0, 0.2, 0.1), Vec3::Zero()},
                                  {3, 1.0, Vec3(5.99, 5, 5), Vec3::Zero(), Vec3::Zero()},
                                  {5, 1.0, Vec3(5, 6.5, 5), Vec3::Zero(), Vec3::Zero()}};
  ParticleSystem particles = make_particles(seeds, 1.0);
  const LeesEdwardsBox box(Vec3::Constant(10.0), 0.0);
  ContactForce term(with_friction(10.0));
  const Vec3 increment = -(2.0 / 7.0) * 1e4 * dt * Vec3(0, 0.2, 0.1);  // F_t on id 7 per step
  // Each list is a new generation, and the term releases its springs (keys them by ids)
  // before the list changes, as the module has it do before every rebuild.
  std::vector<NeighbourPair> listed;
  std::int64_t generation = 0;
  const auto evaluate = [&](const std::vector<NeighbourPair>& pairs) {
    if (!listed.empty()) term.release_pairs(ForceContext{box, listed, dt}, particles);
    listed = pairs;
    particles.clear_forces();
    ForceContext context{box, listed, dt};
    context.pair_generation = ++generation;
    term.add_forces(context, particles);
  };
  evaluate({{0, 1}});
  evaluate({{1, 2}, {0, 2}, {0, 1}});
  ASSERT_EQ(term.contacts(particles).size(), 1u);
  EXPECT_LT((term.contacts(particles)[0].tangential_force - 2.0 * increment).norm(), 1e-13);
  const std::vector<TangentialSpring> springs = term.tangential_springs(particles);
  ASSERT_EQ(springs.size(), 1u);
  EXPECT_EQ(springs[0].id_i, 3u);
  EXPECT_EQ(springs[0].id_j, 7u);

  // Reorder: id 3 first, then 5, then 7 (the springs are released with the old order first).
  term.release_pairs(ForceContext{box, listed, dt}, particles);
  listed.clear();
  ParticleSystem reordered = make_particles(std::vector<ParticleSeed>{seeds[1], seeds[2], seeds[0]}, 1.0);
  particles = reordered;
  evaluate({{0, 2}, {1, 2}});
  ASSERT_EQ(term.contacts(particles).size(), 1u);
  // Particle id 7 (index 2 now) feels 3 increments; the contact's i is now id 3, so its F_t is -that.
  EXPECT_LT((term.contacts(particles)[0].tangential_force + 3.0 * increment).norm(), 1e-13);
  const Vec3 tangential_on_7 = particles.force[2] - particles.force[2].dot(Vec3::UnitX()) * Vec3::UnitX();
  EXPECT_LT((tangential_on_7 - 3.0 * increment).norm(), 1e-12);
}

// A sheared bidisperse suspension at phi = 0.3 with friction and velocity fluctuations, with
// a chosen neighbour skin.
std::unique_ptr<DemModule> frictional_suspension(double skin) {
  const std::vector<double> diameters{1.0, 1.4};
  const std::vector<std::size_t> counts = species_counts(200, diameters, {});
  const double side = cubic_box_side(counts, diameters, 0.3);
  std::vector<double> per_sphere;
  for (std::size_t k = 0; k < counts.size(); ++k) per_sphere.insert(per_sphere.end(), counts[k], diameters[k]);
  const std::vector<Vec3> centres = RandomInsertionPacker(11).pack(per_sphere, Vec3::Constant(side));
  const SimpleShearFlow flow{1.0};
  std::mt19937_64 engine(12);
  std::vector<ParticleSeed> seeds;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    const Vec3 fluctuation(testing::unit_random(engine) - 0.5, testing::unit_random(engine) - 0.5,
                           testing::unit_random(engine) - 0.5);
    seeds.push_back({k, per_sphere[k], centres[k], flow.velocity_at(centres[k]) + fluctuation, Vec3::Zero()});
  }
  std::vector<std::unique_ptr<ForceTerm>> terms = testing::contact_only(with_friction(0.5, 1e3, 5.0));
  terms.push_back(std::make_unique<StokesDrag>(1.0));
  DemOptions options;
  options.timestep = dt;
  options.neighbour_skin = skin;
  return std::make_unique<DemModule>(make_particles(seeds, 1.0), LeesEdwardsBox(Vec3::Constant(side), 1.0),
                                     std::move(terms), options);
}

TEST(ContactHistory, TrajectoryDoesNotDependOnWhenTheNeighbourListIsRebuilt) {
  // Two skins rebuild the list (and wrap the positions into the box) at different steps. The
  // contacts come in the same (i, j) order either way, so the runs differ only by the rounding
  // of the wrap and of the image shifts (~1e-16 relative), grown by the dynamics over 500
  // steps, unless a rebuild loses a spring: one lost spring changes a spin by a whole
  // k_t |s| a dt / I, ~1e-4 of the spins here.
  auto wide = frictional_suspension(0.3);
  auto narrow = frictional_suspension(0.05);
  std::size_t sticking_seen = 0;
  for (int block = 0; block < 10; ++block) {
    wide->advance(50);
    narrow->advance(50);
    for (const ContactRecord& c : narrow->snapshot(Need::contacts).contacts()) {
      sticking_seen += c.state == ContactState::sticking && c.tangential != Vec3::Zero();
    }
  }
  EXPECT_GT(sticking_seen, 20u);
  EXPECT_GT(narrow->neighbour_list()->builds(), wide->neighbour_list()->builds() + 20);
  const ParticleSystem a = wide->wrapped_particles();
  const ParticleSystem b = narrow->wrapped_particles();
  double position = 0.0;
  double velocity = 0.0;
  double spin = 0.0;
  double largest_spin = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    position = std::max(position, (a.position[k] - b.position[k]).norm());
    velocity = std::max(velocity, (a.velocity[k] - b.velocity[k]).norm());
    spin = std::max(spin, (a.angular_velocity[k] - b.angular_velocity[k]).norm());
    largest_spin = std::max(largest_spin, a.angular_velocity[k].norm());
  }
  std::cerr << "differences: position " << position << ", velocity " << velocity << ", spin " << spin
            << " (largest spin " << largest_spin << ")\n";
  EXPECT_LT(position, 1e-10);
  EXPECT_LT(velocity, 1e-10);
  EXPECT_LT(spin, 1e-10 * largest_spin);
}

// Two heavy spheres (rho = 1e4) stacked along y with overlap 0.01, drifting down at -1 with
// a relative slip of 0.01 along z and no other relative motion, in a sheared box. `shift`
// moves the pair down in y (its common x velocity moving with the flow there), so that it can
// straddle the y boundary.
constexpr double heavy = 1e4;
std::unique_ptr<DemModule> drifting_pair(double shift) {
  const SimpleShearFlow flow{1.0};
  const Vec3 common = flow.velocity_at(Vec3(3.0, 3.0 - shift, 3.0)) + Vec3(0.0, -1.0, 0.0);
  std::vector<ParticleSeed> seeds;
  for (const auto& [y, slip] : {std::pair{3.495, 0.005}, std::pair{2.505, -0.005}}) {
    seeds.push_back({seeds.size(), 1.0, Vec3(3.0, y - shift, 3.0), common + Vec3(0.0, 0.0, slip), Vec3::Zero()});
  }
  DemOptions options;
  options.timestep = dt;
  ContactParameters parameters = with_friction(1.0);
  return std::make_unique<DemModule>(make_particles(seeds, heavy), LeesEdwardsBox(Vec3::Constant(6.0), 1.0),
                                     testing::contact_only(parameters), options);
}

TEST(ContactHistory, StickingSpringKeepsItsStretchThroughALeesEdwardsCrossing) {
  // Contact forces depend only on relative positions and velocities, so the pair behaves the
  // same in the middle of the box and across the sheared boundary (there through the image
  // with its x shift and velocity), up to rounding of the different coordinates. The lower
  // pair starts straddling y = 0, and its upper sphere wraps through y = 0 at t ~ 0.3: its
  // image changes, the spring must not.
  auto middle = drifting_pair(0.0);
  auto crossing = drifting_pair(3.2);
  std::vector<std::int32_t> images;
  for (int s = 0; s < 500; ++s) {
    middle->advance(1);
    crossing->advance(1);
    const SnapshotView& reference = middle->snapshot(Need::contacts);
    ASSERT_EQ(reference.contacts().size(), 1u);
    const ContactRecord expected = reference.contacts()[0];
    const SnapshotView& view = crossing->snapshot(Need::contacts);
    ASSERT_EQ(view.contacts().size(), 1u);
    const ContactRecord& got = view.contacts()[0];
    ASSERT_EQ(got.state, ContactState::sticking) << "step " << s;
    ASSERT_LT((got.tangential - expected.tangential).norm(), 1e-9 * expected.tangential.norm()) << "step " << s;
    if (images.empty() || images.back() != got.image[1]) images.push_back(got.image[1]);
  }
  EXPECT_EQ(images.size(), 2u);  // seen through the image below, then in the box
  // The spring is a harmonic tangential oscillator started at slip speed v0 = 0.01: with
  // the mobility 1/m_i + 1/m_j + a_i^2/I_i + a_j^2/I_j = 7/m, omega^2 = 7 k_t/m and
  // |s(t)| = (v0/omega) sin(omega t). 2%: the pair's slight turn and the O((omega dt)^2) step error
  // are far smaller; losing the spring at the crossing (t ~ 0.3) would leave about half of it.
  const double k_t = (2.0 / 7.0) * 1e4;
  const double omega = std::sqrt(7.0 * k_t / (heavy * std::numbers::pi / 6.0));
  const double expected = k_t * (0.01 / omega) * std::sin(omega * 0.5);
  const double f_t = crossing->snapshot(Need::contacts).contacts()[0].tangential.norm();
  EXPECT_NEAR(f_t, expected, 0.02 * expected);
}

class FrictionScene : public SceneFixture {
};

const std::string two_spheres = R"(
run: {steps: 10}
flow: {shear_rate: 0}
integrator: {timestep: 0.001}
)";

const std::string explicit_pair = R"(
box: {size: [6, 6, 6]}
particles:
  density: 10000
  explicit:
    - {position: [3, 3, 3], diameter: 1, velocity: [0, 0, 0.005], angular_velocity: [0, 0, 0.02]}
    - {position: [3.99, 3, 3.001], diameter: 1, velocity: [0, 0.001, -0.005]}
)";

TEST_F(FrictionScene, SceneKeysAreValidated) {
  const std::string particles = explicit_pair;
  EXPECT_EQ(error_key(two_spheres + particles + "forces: {contact: {friction: 0.5, critical_load: 1, cap: reduced}}\n"),
            "");
  EXPECT_EQ(error_key(two_spheres + particles + "forces: {contact: {friction: -0.1}}\n"), "forces.contact.friction");
  EXPECT_EQ(error_key(two_spheres + particles + "forces: {contact: {cap: half}}\n"), "forces.contact.cap");
  EXPECT_EQ(error_key(two_spheres + particles + "forces: {contact: {tangential_ratio: 0}}\n"),
            "forces.contact.tangential_ratio");
  EXPECT_EQ(error_key(two_spheres + particles + "forces: {contact: {critical_load: -1}}\n"),
            "forces.contact.critical_load");
}

TEST_F(FrictionScene, RestartFromFinalContinuesTheSprings) {
  // Heavy spheres (rho = 1e4) that stay in contact for 800 steps. Run, write /final/ to an HDF5 file, start a new run from it: the new run's first forces
  // have the same tangential force, and both continue the same way (no dashpot, no drag, so
  // the forces depend on positions and springs only; the restart differs by rounding).
  const std::string forces = "forces: {contact: {friction: 1}}\n";
  auto first = make_dem_module(scene(two_spheres + explicit_pair + forces));
  first->advance(200);
  const ContactRecord before = first->snapshot(Need::contacts).contacts()[0];
  ASSERT_EQ(before.state, ContactState::sticking);
  ASSERT_GT(before.tangential.norm(), 1.0);

  const std::string path = (std::filesystem::path(::testing::TempDir()) / "friction_restart_test.h5").string();
  {
    Hdf5Output output(path, Hdf5Output::Mode::overwrite);
    first->write_state(output.root().group("final"));
    output.flush();
  }
  {
    const Hdf5Input input(path);
    EXPECT_EQ(input.read_integers("/final/contacts/id_i"), (std::vector<std::int64_t>{0}));
    EXPECT_EQ(input.read_integers("/final/contacts/id_j"), (std::vector<std::int64_t>{1}));
    const std::vector<Vec3> stretch = input.read_vectors("/final/contacts/stretch");
    ASSERT_EQ(stretch.size(), 1u);
    // F_t = -k_t s on id_i = 0, which is the contact's i.
    EXPECT_LT((-(2.0 / 7.0) * 1e4 * stretch[0] - before.tangential).norm(), 1e-12 * before.tangential.norm());
  }
  const std::string restart = two_spheres + "particles: {from: " + path + ", density: 10000}\n";
  auto second = make_dem_module(scene(restart + forces));
  const ContactRecord resumed = second->snapshot(Need::contacts).contacts()[0];
  EXPECT_EQ(resumed.state, ContactState::sticking);
  EXPECT_LT((resumed.tangential - before.tangential).norm(), 1e-14 * before.tangential.norm());

  first->advance(200);
  second->advance(200);
  const ContactRecord a = first->snapshot(Need::contacts).contacts()[0];
  const ContactRecord b = second->snapshot(Need::contacts).contacts()[0];
  EXPECT_GT((a.tangential - before.tangential).norm(), 0.1 * before.tangential.norm());  // it moved on
  EXPECT_LT((a.tangential - b.tangential).norm(), 1e-10 * a.tangential.norm());
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT((first->wrapped_particles().position[k] - second->wrapped_particles().position[k]).norm(), 1e-12);
  }

  // A frictionless scene started from the same file ignores the springs.
  auto dry = make_dem_module(scene(restart + "forces: {contact: {}}\n"));
  EXPECT_EQ(dry->snapshot(Need::contacts).contacts()[0].tangential, Vec3::Zero());
  EXPECT_EQ(dry->snapshot(Need::contacts).contacts()[0].state, ContactState::frictionless);
  MemorySink sink;
  dry->write_state(sink);
  EXPECT_EQ(sink.child("contacts").dataset("id_i").shape, (std::vector<std::size_t>{0}));
  EXPECT_EQ(sink.child("contacts").dataset("stretch").shape, (std::vector<std::size_t>{0, 3}));

  // A file whose /final/contacts names a pair twice is refused at particles.from.
  {
    Hdf5Output output(path, Hdf5Output::Mode::overwrite);
    Sink& final_group = output.root().group("final");
    first->write_state(final_group);
    const std::vector<std::int64_t> ids_i{0, 1};
    const std::vector<std::int64_t> ids_j{1, 0};
    const std::vector<double> stretch(6, 0.0);
    final_group.group("contacts").write("id_i", ids_i, {2});
    final_group.group("contacts").write("id_j", ids_j, {2});
    final_group.group("contacts").write("stretch", stretch, {2, 3});
    output.flush();
  }
  EXPECT_EQ(error_key(restart + forces), "particles.from");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace thicket::physics
