// integrator.multiple_timestep (r-RESPA, Tuckerman, Berne & Martyna 1992): the inner terms on
// substeps, the outer ones once per step (docs/physics.md, "Multiple time steps").
#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "scene_fixture.hpp"
#include "test_systems.hpp"
#include <filesystem>

#include "thicket/framework/hdf5_output.hpp"
#include "thicket/framework/state_reader.hpp"
#include "thicket/physics/dem_module.hpp"
#include "thicket/physics/contact_force.hpp"
#include "thicket/physics/lubrication_force.hpp"
#include "thicket/physics/stokes_drag.hpp"

namespace thicket::physics {
namespace {

// A term that adds nothing: what the split does when one side has no force at all.
class NoForce final : public ForceTerm {
 public:
  [[nodiscard]] std::string_view name() const override { return "nothing"; }
  [[nodiscard]] std::optional<double> pair_reach() const override { return std::nullopt; }
  void add_forces(const ForceContext& context, ParticleSystem& particles) override {
    (void)context;
    (void)particles;
  }
  void add_stress(const ForceContext& context, const ParticleSystem& particles, StressParts& stress) const override {
    (void)context;
    (void)particles;
    (void)stress;
  }
  [[nodiscard]] bool resumable() const override { return true; }
};

// The sheared suspension of dem_module_test.cpp (phi 0.3, fluctuations about the flow) with
// frictional, damped contacts and `second` as the other term.
std::unique_ptr<DemModule> suspension(std::unique_ptr<ForceTerm> second, double dt,
                                      std::optional<MultipleTimestepOptions> multiple, double shear_rate = 1.0) {
  testing::ShearedState state = testing::sheared_state(5);
  ContactParameters contact;
  contact.stiffness = 1e3;
  contact.damping = 5.0;
  contact.friction = 0.5;
  std::vector<std::unique_ptr<ForceTerm>> terms = testing::contact_only(contact);
  terms.push_back(std::move(second));
  DemOptions options;
  options.timestep = dt;
  options.multiple_timestep = std::move(multiple);
  return std::make_unique<DemModule>(std::move(state.particles), LeesEdwardsBox(state.box_size, shear_rate),
                                     std::move(terms), options);
}

MultipleTimestepOptions inner(const std::string& term, double substep_limit) {
  MultipleTimestepOptions options;
  options.inner_terms = {term};
  options.substep_limit = substep_limit;
  return options;
}

TEST(MultipleTimestep, WithoutOuterForcesTheSubstepsAreTheSingleStepAtTheSubstep) {
  // The outer kicks add exactly 0, so a step of 4 substeps of dt/4 is 4 single steps of dt/4,
  // operation for operation: bitwise, springs, list rebuilds and collisions included.
  const double dt = 1e-3;
  auto single = suspension(std::make_unique<NoForce>(), dt / 4.0, std::nullopt);
  auto split = suspension(std::make_unique<NoForce>(), dt, inner("contact", dt / 4.0));
  ASSERT_EQ(split->substeps(), 4);
  single->advance(800);
  split->advance(200);
  ASSERT_GT(single->neighbour_list()->builds(), 1) << "the run should rebuild its list";
  const ParticleSystem& a = single->particles();
  const ParticleSystem& b = split->particles();
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.position[k], b.position[k]) << k;
    ASSERT_EQ(a.velocity[k], b.velocity[k]) << k;
    ASSERT_EQ(a.angular_velocity[k], b.angular_velocity[k]) << k;
  }
}

TEST(MultipleTimestep, WithoutInnerForcesTheStepIsTheOuterTermsSingleStep) {
  // Drag alone on the outer step, nothing inside, no flow (so the drag depends on the velocity
  // alone): the velocities are bitwise the single step's; the positions, drifted in 5 parts,
  // agree to round-off.
  const double dt = 2e-3;
  const auto drag_only = [](double step, std::optional<MultipleTimestepOptions> multiple) {
    testing::ShearedState state = testing::sheared_state(6);
    std::vector<std::unique_ptr<ForceTerm>> terms;
    terms.push_back(std::make_unique<NoForce>());
    terms.push_back(std::make_unique<StokesDrag>(1.0));
    DemOptions options;
    options.timestep = step;
    options.multiple_timestep = std::move(multiple);
    return std::make_unique<DemModule>(std::move(state.particles), LeesEdwardsBox(state.box_size, 0.0),
                                       std::move(terms), options);
  };
  auto single = drag_only(dt, std::nullopt);
  auto split = drag_only(dt, inner("nothing", dt / 5.0));
  ASSERT_EQ(split->substeps(), 5);
  single->advance(300);
  split->advance(300);
  const ParticleSystem& a = single->particles();
  const ParticleSystem& b = split->particles();
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.velocity[k], b.velocity[k]) << k;
    ASSERT_LT((a.position[k] - b.position[k]).norm(), 1e-12 * a.position[k].norm()) << k;
  }
}

// Two equal spheres (d = 1, density 1) meet head on with a Hookean contact on the inner step and
// Stokes drag on the outer one, without flow. The relative motion w = v_2 - v_1 (along x) is
// analytic piece by piece: the drag slows each sphere at rate 1/tau, so w' = -w/tau in flight,
// and in contact the overlap is the damped oscillator x'' + x'/tau + omega^2 x = 0 with
// omega^2 = k_n/m_eff: it leaves after pi/omega_d (omega_d^2 = omega^2 - 1/(4 tau^2)) with
// its speed times exp(-pi/(2 tau omega_d)). Returns w and the gap at `end` from the start
// (gap g0 closing at speed w0).
struct RelativeMotion {
  double speed = 0.0;  // closing speed, > 0 while approaching
  double gap = 0.0;
};
RelativeMotion analytic_collision(double g0, double w0, double tau, double omega, double end) {
  const double meet = -tau * std::log(1.0 - g0 / (w0 * tau));  // g0 = w0 tau (1 - exp(-t/tau))
  const double omega_d = std::sqrt(omega * omega - 1.0 / (4.0 * tau * tau));
  const double leave = meet + std::numbers::pi / omega_d;
  const double w_in = w0 * std::exp(-meet / tau);
  const double w_out = w_in * std::exp(-std::numbers::pi / (2.0 * tau * omega_d));  // now separating
  const double after = end - leave;
  return {-w_out * std::exp(-after / tau), w_out * tau * (1.0 - std::exp(-after / tau))};
}

RelativeMotion simulated_collision(double dt, double substep, double g0, double w0, double k_n, double end) {
  std::vector<std::unique_ptr<ForceTerm>> terms;
  ContactParameters contact;
  contact.stiffness = k_n;
  terms.push_back(std::make_unique<ContactForce>(contact));
  terms.push_back(std::make_unique<StokesDrag>(1.0));
  DemOptions options;
  options.timestep = dt;
  if (substep < dt) options.multiple_timestep = inner("contact", substep);
  DemModule module(make_particles(testing::head_on_pair(g0, 0.5 * w0, Vec3(5, 5, 5)), 1.0),
                   LeesEdwardsBox(Vec3(10, 10, 10), 0.0), std::move(terms), options);
  module.advance(static_cast<std::int64_t>(std::llround(end / dt)));
  const ParticleSystem& p = module.particles();
  const double w = p.velocity[0].x() - p.velocity[1].x();
  return {w, std::abs(p.position[1].x() - p.position[0].x()) - 1.0};
}

TEST(MultipleTimestep, ACollisionDampedByOuterDragConvergesToTheAnalyticMotionAtFirstOrder) {
  // m = pi/6, m_eff = m/2, tau = m/(3 pi eta d) = 1/18; k_n = 2e3 gives omega = 87.4 and
  // t_c = pi/omega = 0.036, zeta = 1/(2 tau omega) = 0.10, a restitution of 0.72. The drag's
  // outer update is the single step's: w decays by (1 - dt/tau) per step, an error of
  // dt/(2 tau) in the decay rate (docs/physics.md, "Time step"), which over the run's time T
  // leaves w off by about (T/tau) dt/(2 tau), 1.8 dt/tau here (allowed: 20% more); the inner
  // substeps (t_c/400) add O((omega dt)^2) ~ 1e-4. So the error must fall at first order in the
  // outer step, from dt = t_c/4 (dt/tau = 0.16, 2.5 times the single step's limit t_c/10) to
  // t_c/8 and t_c/16: each halving at least 1.7x (2 at first order, less a second-order part).
  const double m_eff = std::numbers::pi / 12.0;
  const double tau = 1.0 / 18.0;
  const double k_n = 2e3;
  const double omega = std::sqrt(k_n / m_eff);
  const double t_c = std::numbers::pi / omega;
  const double g0 = 0.02;
  const double w0 = 1.0;
  const double end = 0.2;  // the collision is over by t ~ 0.06
  const RelativeMotion exact = analytic_collision(g0, w0, tau, omega, end);
  ASSERT_GT(exact.gap, 0.0);
  double previous = 0.0;
  for (const int parts : {4, 8, 16}) {
    // A step that divides the run into whole steps and whole substeps.
    const double dt = end / std::ceil(end / (t_c / parts));
    const RelativeMotion split = simulated_collision(dt, dt / std::ceil(dt / (t_c / 400.0)), g0, w0, k_n, end);
    const double error = std::abs(split.speed - exact.speed) / std::abs(exact.speed);
    SCOPED_TRACE("t_c/" + std::to_string(parts) + ": w " + std::to_string(split.speed) + " against " +
                 std::to_string(exact.speed));
    EXPECT_LT(error, 1.2 * (end / tau) * dt / (2.0 * tau));
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 1.7);
    }
    previous = error;
  }
}

TEST(MultipleTimestep, TheModuleRefusesASplitWithoutAnOuterTermOrWithAnUnknownInnerOne) {
  EXPECT_THROW(suspension(std::make_unique<NoForce>(), 1e-3, inner("friction", 1e-4)), std::invalid_argument);
  testing::ShearedState state = testing::sheared_state(5);
  DemOptions options;
  options.multiple_timestep = inner("contact", 1e-4);
  EXPECT_THROW(DemModule(std::move(state.particles), LeesEdwardsBox(state.box_size, 1.0),
                         testing::contact_only({1e3, 0.0}), options),
               std::invalid_argument);
}

TEST(MultipleTimestep, ACheckpointCarriesTheOuterForces) {
  // Resumed after 50 steps from a checkpoint into a module made anew, 50 more steps are
  // bitwise those of 100 uninterrupted ones (the outer kick at the start of a step uses the
  // last step's outer forces, which only the checkpoint holds).
  const double dt = 1e-3;
  auto uninterrupted = suspension(std::make_unique<StokesDrag>(1.0), dt, inner("contact", dt / 3.0));
  auto first = suspension(std::make_unique<StokesDrag>(1.0), dt, inner("contact", dt / 3.0));
  uninterrupted->advance(100);
  first->advance(50);
  const std::string path = (std::filesystem::path(::testing::TempDir()) / "multiple_timestep_checkpoint.h5").string();
  {
    Hdf5Output output(path, Hdf5Output::Mode::overwrite);
    first->write_checkpoint(output.root().group("state"));
    output.flush();
  }
  auto resumed = suspension(std::make_unique<StokesDrag>(1.0), dt, inner("contact", dt / 3.0));
  const Hdf5Input input(path);
  resumed->read_checkpoint(StateReader(input, "/state"));
  resumed->advance(50);
  const ParticleSystem& a = uninterrupted->particles();
  const ParticleSystem& b = resumed->particles();
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a.position[k], b.position[k]) << k;
    ASSERT_EQ(a.velocity[k], b.velocity[k]) << k;
  }
}

TEST(MultipleTimestep, TheLubricationsTouchingPairsAndTheOthersAddUpToTheWhole) {
  // With `touching_pairs: inner` the lubrication is evaluated in two parts, on different steps:
  // the touching pairs' normal resistance, and the rest. At one state the two parts' forces,
  // torques and stress are the whole evaluation's (to the rounding of adding them in two
  // groups), and a part leaves the other's records alone.
  testing::ShearedState state = testing::sheared_state(7, 0.35);
  ParticleSystem& particles = state.particles;
  for (double& a : particles.radius) a *= 1.1;  // phi 0.47: overlapping pairs as well as gaps
  const LeesEdwardsBox box(state.box_size, 1.0);
  NeighbourList list(0.05 * 0.77, 0.15, 1);
  list.build(particles.position, particles.radius, box);
  const LubricationParameters parameters{LubricationModel::full, 1.0, 1e-2, 0.05};
  ForceContext context{box, list.pairs(), 1e-4};
  context.frame = list.frame(box);
  const auto evaluate = [&](LubricationForce& term, PairPart part) {
    particles.clear_forces();
    context.part = part;
    term.add_forces(context, particles);
    return std::pair{particles.force, particles.torque};
  };
  LubricationForce whole(parameters, 0.77);
  const auto [force, torque] = evaluate(whole, PairPart::all);
  LubricationForce split(parameters, 0.77);
  const auto [touching_force, touching_torque] = evaluate(split, PairPart::touching);
  const auto [apart_force, apart_torque] = evaluate(split, PairPart::apart);
  std::size_t touching = 0;
  for (const LubricatedPair& pair : whole.pairs()) touching += pair.touching ? 1 : 0;
  ASSERT_GT(touching, 10u) << "the state should have touching pairs";
  // A touching pair has a record in each part: its normal resistance's, and the rest's.
  ASSERT_EQ(split.pairs().size(), whole.pairs().size() + touching);
  double largest = 0.0;
  for (std::size_t k = 0; k < particles.size(); ++k) largest = std::max(largest, force[k].norm());
  for (std::size_t k = 0; k < particles.size(); ++k) {
    EXPECT_LT((touching_force[k] + apart_force[k] - force[k]).norm(), 1e-13 * largest) << k;
    EXPECT_LT((touching_torque[k] + apart_torque[k] - torque[k]).norm(), 1e-13 * largest) << k;
  }
  StressParts whole_stress;
  StressParts split_stress;
  whole.add_stress(context, particles, whole_stress);
  split.add_stress(context, particles, split_stress);
  EXPECT_LT((whole_stress.lubrication - split_stress.lubrication).norm(), 1e-13 * whole_stress.lubrication.norm());
}

TEST(MultipleTimestep, TheTouchingPairsRidingTheContactLoopAreTheTouchingPartsOwnEvaluation) {
  // On the substeps the lubrication's touching pairs are added inside the contact term's loop
  // (TouchingPairRider): each pair's force is bitwise the touching part's own evaluation (the
  // same geometry, the same resistances at h_min), and the totals agree to the rounding of
  // adding them in another order.
  testing::ShearedState state = testing::sheared_state(8, 0.35);
  ParticleSystem& particles = state.particles;
  for (double& a : particles.radius) a *= 1.1;
  const LeesEdwardsBox box(state.box_size, 1.0);
  NeighbourList list(0.05 * 0.77, 0.15, 1);
  list.build(particles.position, particles.radius, box);
  const LubricationParameters parameters{LubricationModel::full, 1.0, 1e-2, 0.05};
  ContactParameters contact_parameters;
  contact_parameters.stiffness = 1e4;
  contact_parameters.friction = 0.5;
  ForceContext context{box, list.pairs(), 1e-4};
  context.frame = list.frame(box);

  ContactForce contact_alone(contact_parameters);
  LubricationForce lubrication_alone(parameters, 0.77);
  particles.clear_forces();
  contact_alone.add_forces(context, particles);
  context.part = PairPart::touching;
  lubrication_alone.add_forces(context, particles);
  const std::vector<Vec3> force = particles.force;
  const std::vector<Vec3> torque = particles.torque;

  ContactForce contact_carrying(contact_parameters);
  LubricationForce lubrication_riding(parameters, 0.77);
  TouchingPairRider* rider = lubrication_riding.touching_rider();
  ASSERT_NE(rider, nullptr);
  ASSERT_TRUE(contact_carrying.carries_riders());
  particles.clear_forces();
  context.part = PairPart::all;
  context.riders = std::span<TouchingPairRider* const>(&rider, 1);
  contact_carrying.add_forces(context, particles);

  const std::vector<LubricatedPair> alone = lubrication_alone.pairs();
  const std::vector<LubricatedPair> riding = lubrication_riding.pairs();
  ASSERT_GT(alone.size(), 10u);
  ASSERT_EQ(alone.size(), riding.size());
  for (std::size_t k = 0; k < alone.size(); ++k) {
    EXPECT_EQ(alone[k].i, riding[k].i);
    EXPECT_EQ(alone[k].j, riding[k].j);
    EXPECT_EQ(alone[k].force_on_i, riding[k].force_on_i) << k;
    EXPECT_TRUE(riding[k].touching);
  }
  double largest = 0.0;
  for (const Vec3& f : force) largest = std::max(largest, f.norm());
  for (std::size_t k = 0; k < particles.size(); ++k) {
    EXPECT_LT((particles.force[k] - force[k]).norm(), 1e-13 * largest) << k;
    EXPECT_LT((particles.torque[k] - torque[k]).norm(), 1e-13 * largest) << k;
  }
}

using MultipleTimestepScene = SceneFixture;

constexpr const char* lubricated_scene = R"(
seed: 2
particles: {count: 100, diameters: [1.0, 1.4]}
volume_fraction: 0.4
flow: {shear_rate: 1.0, stokes_number: 0.04}
forces:
  contact: {stiffness: 1.0e7}
  lubrication: {gap_min: 1.0e-2}
  drag: {}
integrator: {timestep: auto, safety: 5, multiple_timestep: {inner: contact}}
run: {strain: 0.01}
)";

TEST_F(MultipleTimestepScene, TheStepFollowsTheOuterTermsAndTheSubstepTheInnerOne) {
  const Settings settings = scene(lubricated_scene);
  const std::unique_ptr<PhysicsModule> module = registry_.make_physics(settings);
  const auto& dem = dynamic_cast<const DemModule&>(*module);
  // m_eff of two small spheres at St 0.04: rho = 0.04, m = rho pi/6; t_c/10 at k_n = 1e7, and
  // 0.5 tau_v from the lubrication's own rule (the step without the contact term).
  const double m_eff = 0.5 * 0.04 * std::numbers::pi / 6.0;
  const double substep_limit = 0.1 * std::numbers::pi * std::sqrt(m_eff / 1e7);
  std::string step_rule;
  for (const auto& [key, value] : module->facts()) {
    if (key == "timestep_rule") step_rule = value;
  }
  EXPECT_NE(step_rule.find("viscous time"), std::string::npos) << step_rule;
  // By default the lubrication of the touching pairs goes with the contacts.
  std::string split;
  for (const auto& [key, value] : module->facts()) {
    if (key == "multiple_timestep") split = value;
  }
  EXPECT_NE(split.find("contact, lubrication (touching pairs) on"), std::string::npos) << split;
  EXPECT_NE(split.find("drag, lubrication (pairs apart) once per step"), std::string::npos) << split;
  EXPECT_EQ(dem.substeps(), static_cast<std::int64_t>(std::ceil(dem.timestep() / substep_limit)));
  EXPECT_GE(dem.substeps(), 2);
}

TEST_F(MultipleTimestepScene, MistakesAreLocatedErrors) {
  const auto with = [](const std::string& multiple) {
    std::string text = lubricated_scene;
    const std::string old = "multiple_timestep: {inner: contact}";
    text.replace(text.find(old), old.size(), "multiple_timestep: " + multiple);
    return text;
  };
  EXPECT_EQ(error_key(with("{inner: friction}")), "integrator.multiple_timestep.inner");
  EXPECT_NE(last_message_.find("contact, drag, lubrication"), std::string::npos) << last_message_;
  // t_c/10 at k_n = 1e7 is 1.6e-5.
  EXPECT_EQ(error_key(with("{inner: contact, inner_timestep: 1.0e-4}")), "integrator.multiple_timestep.inner_timestep");
  EXPECT_NE(last_message_.find("contact time"), std::string::npos) << last_message_;
  std::string alone = with("{inner: contact}");
  for (const std::string line : {"  lubrication: {gap_min: 1.0e-2}\n", "  drag: {}\n"}) {
    alone.erase(alone.find(line), line.size());
  }
  alone.replace(alone.find("flow: {shear_rate: 1.0, stokes_number: 0.04}"), 44, "flow: {shear_rate: 1.0}");
  EXPECT_EQ(error_key(alone), "integrator.multiple_timestep.inner");
  EXPECT_NE(last_message_.find("outer term"), std::string::npos) << last_message_;
  // The implicit squeeze is solved on the single step only.
  std::string implicit = with("{inner: contact}");
  const std::string lubrication = "lubrication: {gap_min: 1.0e-2}";
  implicit.replace(implicit.find(lubrication), lubrication.size(), "lubrication: {gap_min: 1.0e-2, squeeze: implicit}");
  EXPECT_EQ(error_key(implicit), "integrator.multiple_timestep.inner");
  EXPECT_NE(last_message_.find("implicit"), std::string::npos) << last_message_;
}

}  // namespace
}  // namespace thicket::physics
