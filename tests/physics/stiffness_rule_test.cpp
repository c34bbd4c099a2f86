// `forces.contact.stiffness: auto`: the rule alone on synthetic overlaps, the contact term's
// springs across a change of k_n, and the rule inside a sheared module.
#include "thicket/physics/stiffness_rule.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include <gtest/gtest.h>

#include "test_systems.hpp"
#include "thicket/framework/memory_sink.hpp"
#include "thicket/framework/simulation_error.hpp"
#include "thicket/physics/contact_force.hpp"
#include "thicket/physics/dem_module.hpp"

namespace thicket::physics {
namespace {

// Hard spheres: the forces do not depend on k_n, so every overlap is F/k_n. `contacts`
// contacts carry the force `force` each, the largest `peak` times that.
OverlapSample hard_sphere_sample(double stiffness, double force, double peak = 4.0, std::size_t contacts = 100) {
  OverlapSample sample;
  sample.contacts = contacts;
  sample.overlap_sum = static_cast<double>(contacts) * force / stiffness;
  sample.largest_overlap = peak * force / stiffness;
  return sample;
}

StiffnessRuleSettings rule_settings() {
  StiffnessRuleSettings settings;
  settings.target_overlap = 1e-3;
  settings.initial_stiffness = 1e2;
  settings.window_strain = 0.1;
  settings.until_strain = 1.0;
  settings.tolerance = 0.1;
  return settings;
}

// Drives the rule with hard-sphere samples at a strain of 1e-3 per step, to strain `end`.
void drive(StiffnessRule& rule, double force, double end, double peak = 4.0) {
  Clock clock;
  const double step_strain = 1e-3;
  while (clock.strain < end) {
    ++clock.step;
    clock.strain = static_cast<double>(clock.step) * step_strain;
    clock.time = clock.strain;
    (void)rule.update(hard_sphere_sample(rule.stiffness(), force, peak), clock, step_strain);
  }
}

TEST(StiffnessRule, FindsTheHardSphereStiffnessOfTheTargetAndThenHoldsIt) {
  // Mean overlap F/k_n = 1e-3 d_s needs k_n = F/1e-3 = 5e4 for F = 50. From 10 the first
  // windows are bounded by the factor 10 per window, then one window lands on it exactly.
  StiffnessRuleSettings settings = rule_settings();
  settings.initial_stiffness = 10.0;
  settings.smallest_stiffness = 1.0;
  StiffnessRule rule(settings, 1.0);
  drive(rule, 50.0, 2.0);
  EXPECT_NEAR(rule.stiffness(), 5e4, 1e-9 * 5e4);
  EXPECT_TRUE(rule.settled());
  ASSERT_EQ(rule.changes().size(), 4u);
  EXPECT_DOUBLE_EQ(rule.changes()[0].to, 1e2);  // bounded: 5000 x too soft, factor 10
  EXPECT_DOUBLE_EQ(rule.changes()[1].to, 1e3);
  EXPECT_DOUBLE_EQ(rule.changes()[2].to, 1e4);
  EXPECT_NEAR(rule.changes()[3].measured, 5e-3, 1e-12);
  for (const StiffnessChange& change : rule.changes()) EXPECT_LT(change.clock.strain, 1.0);
  EXPECT_NEAR(*rule.last_measured(), 1e-3, 1e-12);
  // From the second window (k_n = 1e2) to the last (5e4): overlap ~ 1/k_n exactly.
  ASSERT_TRUE(rule.response_exponent());
  EXPECT_NEAR(*rule.response_exponent(), 1.0, 1e-12);
  EXPECT_FALSE(rule.jammed());
}

TEST(StiffnessRule, OverlapsThatIgnoreKnAreAJammedStateAndKnIsNotRaisedForever) {
  // A jammed solid: overlaps set by geometry, 5e-3 d_s whatever k_n.
  StiffnessRule rule(rule_settings(), 1.0);
  Clock clock;
  for (int s = 1; s <= 2000; ++s) {
    clock.step = s;
    clock.strain = s * 1e-3;
    OverlapSample sample{100, 100 * 5e-3, 2e-2};
    (void)rule.update(sample, clock, 1e-3);
  }
  EXPECT_TRUE(rule.jammed());
  ASSERT_TRUE(rule.response_exponent());
  EXPECT_NEAR(*rule.response_exponent(), 0.0, 1e-12);
  // Three rises of 5x after the reference (the second window, at 5e2), to 125x it, showed it;
  // none after.
  EXPECT_EQ(rule.changes().size(), 4u);
  EXPECT_NEAR(rule.stiffness(), 6.25e4, 1e-8);
  EXPECT_NE(rule.explanation().find("JAMMED"), std::string::npos) << rule.explanation();
}

TEST(StiffnessRule, NearTheTargetTheLoadsOfTheWindowsAreAveraged) {
  // A stress that alternates 0.6 F and 1.4 F from window to window (F = 50), as near jamming:
  // the last window alone would leave k_n 40% off F/target; the mean load lands on it.
  StiffnessRuleSettings settings = rule_settings();
  settings.initial_stiffness = 5e4;  // already at F/target: only the noise acts
  settings.tolerance = 0.05;
  StiffnessRule rule(settings, 1.0);
  Clock clock;
  for (int s = 1; s <= 2000; ++s) {
    clock.step = s;
    clock.strain = s * 1e-3;
    const int window = (s - 1) / 100;  // windows of 100 steps (strain 0.1)
    const double force = 50.0 * (window % 2 == 0 ? 0.6 : 1.4);
    (void)rule.update(hard_sphere_sample(rule.stiffness(), force), clock, 1e-3);
  }
  // The last window alone (1.4 F) would have left 7e4.
  EXPECT_NEAR(rule.stiffness(), 5e4, 0.1 * 5e4);
}

TEST(StiffnessRule, TheMaxStatisticHoldsTheLargestOverlapAtTheTarget) {
  StiffnessRuleSettings settings = rule_settings();
  settings.statistic = OverlapStatistic::max;
  StiffnessRule rule(settings, 0.5);  // overlaps relative to d_s = 0.5
  drive(rule, 50.0, 2.0, /*peak=*/4.0);
  // largest overlap 4 F/k_n = 1e-3 x 0.5  =>  k_n = 4 x 50 / 5e-4 = 4e5.
  EXPECT_NEAR(rule.stiffness(), 4e5, 1e-9 * 4e5);
}

TEST(StiffnessRule, TheLastChangeComesOnTheStepBeforeUntilAndNoneAfter) {
  StiffnessRuleSettings settings = rule_settings();
  settings.window_strain = 10.0;  // one window, closed by `until` alone
  settings.until_strain = 0.25;
  StiffnessRule rule(settings, 1.0);
  Clock clock;
  const double step_strain = 0.01;
  std::optional<Clock> changed_at;
  for (int s = 1; s <= 100; ++s) {
    clock.step = s;
    clock.strain = s * step_strain;
    // After the window the samples say something else entirely: they must not be heeded.
    const double force = clock.strain < 0.25 ? 50.0 : 5000.0;
    if (rule.update(hard_sphere_sample(rule.stiffness(), force), clock, step_strain)) changed_at = clock;
  }
  ASSERT_TRUE(changed_at);
  EXPECT_EQ(changed_at->step, 24);  // strain 0.24: the next step, at 0.25, has the new k_n
  EXPECT_EQ(rule.changes().size(), 1u);
  EXPECT_TRUE(rule.settled());
  EXPECT_DOUBLE_EQ(rule.stiffness(), 1e3);  // 500 x too soft, bounded by the factor 10
}

TEST(StiffnessRule, WithinTheToleranceNothingChanges) {
  StiffnessRuleSettings settings = rule_settings();
  settings.initial_stiffness = 5e4 * 1.09;  // 9% too stiff, tolerance 10%
  StiffnessRule rule(settings, 1.0);
  drive(rule, 50.0, 2.0);
  EXPECT_TRUE(rule.changes().empty());
  EXPECT_DOUBLE_EQ(rule.stiffness(), settings.initial_stiffness);
  EXPECT_EQ(rule.windows(), 10);
}

TEST(StiffnessRule, TheBoundsHoldAndTheExplanationSaysSo) {
  StiffnessRuleSettings settings = rule_settings();
  settings.largest_stiffness = 2e3;
  StiffnessRule rule(settings, 1.0);
  drive(rule, 50.0, 2.0);
  EXPECT_DOUBLE_EQ(rule.stiffness(), 2e3);
  EXPECT_NE(rule.explanation().find("bound"), std::string::npos) << rule.explanation();
  // What the cut change asked for: the load 50 wants 5e4, a window may raise k_n 10x, so 2e4.
  EXPECT_NE(rule.explanation().find("asked for k_n 20000"), std::string::npos) << rule.explanation();
  EXPECT_THROW(StiffnessRule(StiffnessRuleSettings{.initial_stiffness = 1e13}, 1.0), std::invalid_argument);
}

TEST(StiffnessRule, OffTargetAtTheEndOnlyOnceSettledAtABoundOrJammed) {
  // The load 50 wants k_n 5e4 (target 1e-3); the bound 2e3 holds it 25x off.
  StiffnessRuleSettings settings = rule_settings();
  settings.largest_stiffness = 2e3;
  StiffnessRule bounded(settings, 1.0);
  drive(bounded, 50.0, 0.5);
  EXPECT_FALSE(bounded.settled());
  EXPECT_FALSE(bounded.off_target_at_end()) << "before settling there is no verdict";
  drive(bounded, 50.0, 2.0);
  ASSERT_TRUE(bounded.settled());
  const std::optional<std::string> verdict = bounded.off_target_at_end();
  ASSERT_TRUE(verdict);
  EXPECT_NE(verdict->find("at its bound 2000"), std::string::npos) << *verdict;
  EXPECT_NE(verdict->find("25 x the target"), std::string::npos) << *verdict;
  EXPECT_NE(verdict->find("raise forces.contact.auto_stiffness.largest"), std::string::npos) << *verdict;
  // Too stiff at the lower bound: the other key to change.
  settings = rule_settings();
  settings.initial_stiffness = settings.smallest_stiffness = 1e6;
  StiffnessRule floor(settings, 1.0);
  drive(floor, 50.0, 2.0);
  ASSERT_TRUE(floor.off_target_at_end());
  EXPECT_NE(floor.off_target_at_end()->find("lower forces.contact.auto_stiffness.smallest"), std::string::npos);
  // On target within the bounds: none.
  StiffnessRule free(rule_settings(), 1.0);
  drive(free, 50.0, 2.0);
  ASSERT_TRUE(free.settled());
  EXPECT_FALSE(free.off_target_at_end()) << free.explanation();
  // A jammed state (overlaps 5e-3 d_s whatever k_n): off target, and said to be jammed.
  StiffnessRule jammed(rule_settings(), 1.0);
  Clock clock;
  for (int s = 1; s <= 2000; ++s) {
    clock.step = s;
    clock.strain = s * 1e-3;
    (void)jammed.update(OverlapSample{100, 100 * 5e-3, 2e-2}, clock, 1e-3);
  }
  ASSERT_TRUE(jammed.jammed());
  ASSERT_TRUE(jammed.off_target_at_end());
  EXPECT_NE(jammed.off_target_at_end()->find("jammed"), std::string::npos) << *jammed.off_target_at_end();
}

TEST(StiffnessRule, AnOverlapNearTheGuardsBoundClosesTheWindowAtOnce) {
  StiffnessRuleSettings settings = rule_settings();
  settings.window_strain = 0.5;
  StiffnessRule rule(settings, 1.0);
  Clock clock;
  int closed_at = 0;
  for (int s = 1; s <= 400 && closed_at == 0; ++s) {
    clock.step = s;
    clock.strain = s * 1e-3;
    // Largest overlap 0.06 d_s from step 1: the window closes after its first 100 steps
    // (not at once: right after a change the overlaps are still the old k_n's).
    if (rule.update(hard_sphere_sample(rule.stiffness(), 1.5, 4.0), clock, 1e-3)) closed_at = s;
  }
  EXPECT_EQ(closed_at, 100);
  EXPECT_DOUBLE_EQ(rule.stiffness(), 1e3);
}

TEST(StiffnessRule, HistoryIsWrittenWithTheRule) {
  StiffnessRule rule(rule_settings(), 1.0);
  drive(rule, 50.0, 2.0);
  MemorySink sink;
  write_stiffness_history(sink, rule);
  EXPECT_DOUBLE_EQ(std::get<double>(sink.attribute("stiffness")), rule.stiffness());
  EXPECT_EQ(std::get<std::int64_t>(sink.attribute("count")), 3);
  EXPECT_EQ(std::get<std::string>(sink.attribute("statistic")), "mean");
  ASSERT_EQ(sink.dataset("to").values.size(), 3u);
  EXPECT_DOUBLE_EQ(sink.dataset("to").values.back(), rule.stiffness());
}

// ---- the contact term: a change of k_n keeps every tangential force ----

struct TwoTouchingSpheres {
  ParticleSystem particles =
      make_particles(std::vector<ParticleSeed>{{0, 1.0, Vec3(5.0, 5.0, 5.0), Vec3::Zero(), Vec3::Zero()},
                                               {1, 1.0, Vec3(5.999, 5.0, 5.0), Vec3::Zero(), Vec3::Zero()}},
                     1.0);
  LeesEdwardsBox box{Vec3::Constant(10.0), 0.0};
  std::vector<NeighbourPair> pairs{{0, 1}};

  Contact evaluate(ContactForce& term, bool advance_history) {
    particles.clear_forces();
    ForceContext context{box, pairs, 1e-3};
    context.advance_history = advance_history;
    term.add_forces(context, particles);
    return term.contacts(particles).front();
  }
};

TEST(AdjustableStiffness, ARaisedStiffnessKeepsTheTangentialForceAndScalesTheNormalOne) {
  for (const double mu : {10.0, 0.2}) {  // sticking, then sliding before the change
    TwoTouchingSpheres pair;
    ContactForce term({.stiffness = 1e4, .friction = mu});
    pair.particles.velocity[0] = Vec3(0.0, 0.3, 0.1);  // tangential slip builds the spring
    Contact before;
    for (int s = 0; s < 20; ++s) before = pair.evaluate(term, true);
    ASSERT_EQ(before.state, mu > 1.0 ? ContactState::sticking : ContactState::sliding);
    term.set_stiffness(1e5);
    const Contact after = pair.evaluate(term, false);  // no slip added: only k_n changed
    EXPECT_LT((after.tangential_force - before.tangential_force).norm(), 1e-12 * before.tangential_force.norm());
    EXPECT_NEAR(after.normal_force, 10.0 * before.normal_force, 1e-9 * after.normal_force);
    EXPECT_LT((after.tangential_stretch - 0.1 * before.tangential_stretch).norm(),
              1e-12 * before.tangential_stretch.norm());
    // The cap grew tenfold with F_n, so a sliding contact now sticks.
    EXPECT_EQ(after.state, ContactState::sticking);
    const OverlapSample sample = term.overlap_sample(pair.particles);
    EXPECT_EQ(sample.contacts, 1u);
    EXPECT_NEAR(sample.overlap_sum, 1e-3, 1e-12);
    EXPECT_NEAR(sample.largest_overlap, 1e-3, 1e-12);
  }
}

// ---- the rule inside a sheared module ----

TEST(StiffnessRuleInAModule, KnSettlesBeforeUntilTheStepFollowsItAndTheOverlapMeetsTheTarget) {
  // A sheared suspension at phi = 0.3 (dashpot and drag, which holds it in a steady state within
  // a few drag times, 0.06): binary collisions whose overlap grows as v sqrt(m_eff/k_n), not as
  // 1/k_n, so the rule needs more than one window, which is what it is for. Target: a mean
  // overlap of 2e-3 d_s.
  testing::ShearedState state = testing::sheared_state(8);
  const double m_eff = 0.5 * *std::min_element(state.particles.mass.begin(), state.particles.mass.end());
  const auto contact_step = [m_eff](double k) { return std::numbers::pi * std::sqrt(m_eff / k) / 50.0; };
  DemOptions options;
  StiffnessRuleSettings rule = {.target_overlap = 2e-3, .initial_stiffness = 30.0, .window_strain = 0.1,
                                .until_strain = 2.0, .tolerance = 0.15, .smallest_stiffness = 1.0};
  options.stiffness_rule = rule;
  options.timestep_for_stiffness = contact_step;
  options.timestep = contact_step(rule.initial_stiffness);
  // The step's facts at a k_n, as the scene factory writes them (here only the step itself).
  options.step_facts_for_stiffness = [contact_step](double k) {
    return std::vector<std::pair<std::string, std::string>>{{"timestep", std::to_string(contact_step(k))}};
  };
  options.facts = {{"timestep", "the initial step"}};
  std::vector<std::unique_ptr<ForceTerm>> terms = testing::contact_only({.stiffness = 30.0, .damping = 1.0});
  terms.push_back(std::make_unique<StokesDrag>(1.0));
  auto module = std::make_unique<DemModule>(std::move(state.particles), LeesEdwardsBox(state.box_size, 1.0),
                                            std::move(terms), options);
  // Run to strain 2 (the velocity fluctuations of the start decay over the first strain unit,
  // and the collisions soften with them), then measure the mean overlap over strain 2 .. 3.
  while (module->clock().strain < 2.0) module->advance(1);
  ASSERT_TRUE(module->stiffness_rule()->settled());
  const double settled = module->stiffness_rule()->stiffness();
  EXPECT_GT(settled, 1e3);
  EXPECT_DOUBLE_EQ(module->timestep(), contact_step(settled));
  for (const StiffnessChange& change : module->stiffness_rule()->changes()) EXPECT_LT(change.clock.strain, 2.0);
  double sum = 0.0;
  std::int64_t steps = 0;
  double time = module->clock().time;
  while (module->clock().strain < 3.0) {
    module->advance(1);
    time += module->timestep();
    const SnapshotView& view = module->snapshot(Need::contacts);
    if (view.contacts().empty()) continue;
    double overlap = 0.0;
    for (const ContactRecord& c : view.contacts()) overlap += c.overlap;
    sum += overlap / static_cast<double>(view.contacts().size());
    ++steps;
  }
  EXPECT_DOUBLE_EQ(module->stiffness_rule()->stiffness(), settled);
  // The clock counts the steps of the new size from the change on.
  EXPECT_NEAR(module->clock().time, time, 1e-9);
  // The rule's tolerance (15%), the sampling error of a few hundred collisions, and the rule's
  // mean of the loads of windows at k_n within 2x of each other, exact for hard spheres but
  // biased for collisions, whose overlaps go as k_n^-1/2: 35% (21% seen).
  EXPECT_NEAR(sum / static_cast<double>(steps), 2e-3, 0.35 * 2e-3);
  bool explained = false;
  std::vector<std::string> steps_told;
  for (const auto& [key, value] : module->facts()) {
    explained = explained || key == "contact_stiffness_rule";
    if (key == "timestep") steps_told.push_back(value);
  }
  EXPECT_TRUE(explained);
  // The facts describe the step of the k_n held, not the initial one, and only once.
  EXPECT_EQ(steps_told, std::vector<std::string>{std::to_string(contact_step(settled))});
  ASSERT_FALSE(module->figures().empty());
  EXPECT_EQ(module->figures()[0].first, "contact_stiffness");
  EXPECT_DOUBLE_EQ(module->figures()[0].second, settled);
  EXPECT_FALSE(module->stiffness_rule()->jammed());
}

// The module that runs it: with off_target: stop, the step on which the rule settles off target
// ends the run (RunStoppedByScene); without it, the same run goes on past `until`.
TEST(StiffnessRuleInAModule, OffTargetStopEndsTheRunOnTheStepTheRuleSettles) {
  const auto run_to = [](bool stop, double end) {
    testing::ShearedState state = testing::sheared_state(8);
    const double m_eff = 0.5 * *std::min_element(state.particles.mass.begin(), state.particles.mass.end());
    const auto contact_step = [m_eff](double k) { return std::numbers::pi * std::sqrt(m_eff / k) / 50.0; };
    DemOptions options;
    // The first test's collisions settle near k_n 1e3-1e4 (target 2e-3): a bound of 100 holds k_n far too soft.
    options.stiffness_rule = StiffnessRuleSettings{.target_overlap = 2e-3, .initial_stiffness = 30.0,
                                                   .window_strain = 0.1, .until_strain = 0.5, .tolerance = 0.15,
                                                   .smallest_stiffness = 1.0, .largest_stiffness = 100.0,
                                                   .stop_off_target = stop};
    options.timestep_for_stiffness = contact_step;
    options.timestep = contact_step(30.0);
    std::vector<std::unique_ptr<ForceTerm>> terms = testing::contact_only({.stiffness = 30.0, .damping = 1.0});
    terms.push_back(std::make_unique<StokesDrag>(1.0));
    auto module = std::make_unique<DemModule>(std::move(state.particles), LeesEdwardsBox(state.box_size, 1.0),
                                              std::move(terms), options);
    while (module->clock().strain < end) module->advance(1);
    return module;
  };
  const auto going_on = run_to(false, 0.6);
  ASSERT_TRUE(going_on->stiffness_rule()->settled());
  ASSERT_TRUE(going_on->stiffness_rule()->off_target_at_end()) << going_on->stiffness_rule()->explanation();
  try {
    (void)run_to(true, 0.6);
    FAIL() << "the run went on past the warm-up";
  } catch (const RunStoppedByScene& stop) {
    const std::string why = stop.what();
    EXPECT_NE(why.find("at its bound 100"), std::string::npos) << why;
    EXPECT_NE(why.find("off_target: stop"), std::string::npos) << why;
    // The step of the last window, before `until`, whose strain it names.
    EXPECT_NE(why.find("(strain 0.49"), std::string::npos) << why;
  }
}

}  // namespace
}  // namespace thicket::physics
