#include "thicket/physics/timestep_rule.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include <gtest/gtest.h>

namespace thicket::physics {
namespace {

TEST(TimestepRule, AutoIsTheSmallestFractionOfTheModelsTimescales) {
  TimescaleInputs inputs;
  inputs.smallest_mass = std::numbers::pi / 6.0 * 0.1;  // d = 1, rho = 0.1
  inputs.smallest_diameter = 1.0;
  inputs.contact_stiffness = 1e4;
  inputs.drag_viscosity = 1.0;
  inputs.shear_rate = 1.0;
  const std::vector<Timescale> scales = model_timescales(inputs);
  const double t_c = std::numbers::pi * std::sqrt(0.5 * inputs.smallest_mass / 1e4);
  const double tau = inputs.smallest_mass / (3.0 * std::numbers::pi);
  ASSERT_EQ(scales.size(), 2u);
  EXPECT_NEAR(scales[0].value, t_c, 1e-15);
  EXPECT_NEAR(scales[1].value, tau, 1e-15);

  const TimestepChoice automatic = choose_timestep(scales, std::nullopt, 0.5);
  EXPECT_TRUE(automatic.automatic);
  EXPECT_NEAR(automatic.timestep, 0.5 * std::min(t_c / 50.0, 0.1 * tau), 1e-15);
  EXPECT_EQ(automatic.limiting_scale, scales[0].name);  // t_c/50 = 2.3e-5 < 0.1 tau = 5.6e-4
  ASSERT_TRUE(automatic.stable_limit.has_value());
  EXPECT_NEAR(*automatic.stable_limit, t_c / 10.0, 1e-15);

  const TimestepChoice fixed = choose_timestep(scales, 1e-3, 1.0);
  EXPECT_FALSE(fixed.automatic);
  EXPECT_EQ(fixed.timestep, 1e-3);
}

TEST(TimestepRule, DragAloneLimitsAtTwiceItsTime) {
  TimescaleInputs inputs;
  inputs.smallest_mass = 1.0;
  inputs.smallest_diameter = 1.0;
  inputs.drag_viscosity = 2.0;
  const TimestepChoice choice = choose_timestep(model_timescales(inputs), std::nullopt, 1.0);
  const double tau = 1.0 / (6.0 * std::numbers::pi);
  EXPECT_NEAR(choice.timestep, 0.1 * tau, 1e-15);
  EXPECT_NEAR(*choice.stable_limit, 2.0 * tau, 1e-15);
}

TEST(TimestepRule, WithoutForcesTheFlowTimeSetsTheStepAndNothingLimitsIt) {
  TimescaleInputs inputs;
  inputs.smallest_mass = 1.0;
  inputs.smallest_diameter = 1.0;
  inputs.shear_rate = 4.0;
  const TimestepChoice choice = choose_timestep(model_timescales(inputs), std::nullopt, 1.0);
  EXPECT_NEAR(choice.timestep, 1e-3 / 4.0, 1e-18);
  EXPECT_FALSE(choice.stable_limit.has_value());
}

TEST(TimestepRule, ViscousTimeIsTheReducedMassOverTheSqueezeResistanceAtTheMinimumGap) {
  // Equal spheres of radius a: m_eff = m/2, resistance (3/2) pi eta a^2/(gap_min a); `full`
  // adds X = 6 pi eta a (9/40) ln(1/gap_min) (beta = 1).
  const double a = 0.5;
  const double mass = 0.3;
  const LubricationTimescaleInputs normal{2.0, 1e-3, false};
  const double squeeze = 1.5 * std::numbers::pi * 2.0 * a * a / (1e-3 * a);
  EXPECT_NEAR(viscous_time({a, mass}, {a, mass}, normal), 0.5 * mass / squeeze, 1e-15);
  const LubricationTimescaleInputs full{2.0, 1e-3, true};
  const double log_squeeze = 6.0 * std::numbers::pi * 2.0 * a * 9.0 / 40.0 * std::log(1e3);
  EXPECT_NEAR(viscous_time({a, mass}, {a, mass}, full), 0.5 * mass / (squeeze + log_squeeze), 1e-15);
  // Unequal: m_i m_j/(m_i + m_j) over 6 pi eta (a_i a_j/(a_i + a_j))^2 / (gap_min (a_i + a_j)/2).
  const double reduced = 0.3 * 0.8 / 1.1;
  const double resistance = 6.0 * std::numbers::pi * 2.0 * std::pow(0.5 * 0.7 / 1.2, 2) / (1e-3 * 0.6);
  EXPECT_NEAR(viscous_time({0.5, 0.3}, {0.7, 0.8}, normal), reduced / resistance, 1e-15);
}

TEST(TimestepRule, AutoTakesTenthOfTheViscousTimeWhenItIsTheSmallestAndAFixedStepAboveItIsUnstable) {
  // d = 1 and d = 1.4 at rho = 1, k_n = 1e4, drag and lubrication at gap_min = 1e-3:
  // tau_v(small, small) = (m_s/2)/(1.5 pi a^2/(1e-3 a)) = 1.2e-4 -> auto 1.2e-5, below
  // t_c/50 = 3.2e-4 and 0.1 tau_drag = 5.6e-3. With equal densities the smallest pair is the
  // shortest (tau_v ~ beta (1 + beta)^3/(1 + beta^3) a_s^2 grows with beta), but all three
  // pairs are evaluated: the scale is the minimum of them.
  const double rho = 1.0;
  const auto mass_of = [&](double a) { return rho * 4.0 / 3.0 * std::numbers::pi * a * a * a; };
  TimescaleInputs inputs;
  inputs.smallest_mass = mass_of(0.5);
  inputs.smallest_diameter = 1.0;
  inputs.contact_stiffness = 1e4;
  inputs.drag_viscosity = 1.0;
  inputs.lubrication = LubricationTimescaleInputs{1.0, 1e-3, false};
  inputs.species = {{0.5, mass_of(0.5)}, {0.7, mass_of(0.7)}};
  inputs.shear_rate = 1.0;
  const std::vector<Timescale> scales = model_timescales(inputs);
  const auto lubrication = std::find_if(scales.begin(), scales.end(),
                                        [](const Timescale& scale) { return scale.key == "lubrication_time"; });
  ASSERT_NE(lubrication, scales.end());
  const double small_small = 0.5 * mass_of(0.5) / (1.5 * std::numbers::pi * 0.25 / (1e-3 * 0.5));
  const double candidates[] = {viscous_time(inputs.species[0], inputs.species[0], *inputs.lubrication),
                               viscous_time(inputs.species[0], inputs.species[1], *inputs.lubrication),
                               viscous_time(inputs.species[1], inputs.species[1], *inputs.lubrication)};
  EXPECT_NEAR(lubrication->value, small_small, 1e-15);
  EXPECT_EQ(lubrication->value, *std::min_element(std::begin(candidates), std::end(candidates)));
  EXPECT_NE(lubrication->name.find("d = 1 with d = 1"), std::string::npos) << lubrication->name;

  const TimestepChoice automatic = choose_timestep(scales, std::nullopt, 0.8);
  EXPECT_NEAR(automatic.timestep, 0.8 * 0.1 * small_small, 1e-18);
  EXPECT_EQ(automatic.limiting_scale, lubrication->name);
  // The fixed-step limit is tau_v / 2 (at tau_v the study's dense runs went wrong).
  ASSERT_TRUE(automatic.stable_limit.has_value());
  EXPECT_NEAR(*automatic.stable_limit, 0.5 * small_small, 1e-15);
  EXPECT_EQ(automatic.stable_limit_scale, lubrication->name);
}

TEST(TimestepRule, WithAContactDashpotThePairsViscousTimeHoldsTheSumOfBothDampingRates) {
  // In overlap a pair feels the lubrication at h_min and the dashpot together: the viscous time
  // is m_eff/(R(h_min) + gamma_n), per pair (gamma_n = 2 zeta sqrt(m_eff k_n) with a ratio), so
  // the step resolves the sum. Here (d = 1 and 1.4, rho 0.04, gap_min 1e-2, k_n = 1e6,
  // critical) the dashpot's rate is comparable with the lubrication's: the step must shrink
  // by about half against the lubrication alone.
  const double rho = 0.04;
  const auto mass_of = [&](double a) { return rho * 4.0 / 3.0 * std::numbers::pi * a * a * a; };
  TimescaleInputs inputs;
  inputs.smallest_mass = mass_of(0.5);
  inputs.smallest_diameter = 1.0;
  inputs.contact_stiffness = 1e6;
  inputs.lubrication = LubricationTimescaleInputs{1.0, 1e-2, true};
  inputs.species = {{0.5, mass_of(0.5)}, {0.7, mass_of(0.7)}};
  inputs.shear_rate = 1.0;
  const auto lubrication_time = [](const std::vector<Timescale>& scales) {
    const auto found = std::find_if(scales.begin(), scales.end(),
                                    [](const Timescale& scale) { return scale.key == "lubrication_time"; });
    EXPECT_NE(found, scales.end());
    return found == scales.end() ? Timescale{} : *found;
  };
  const double undamped = lubrication_time(model_timescales(inputs)).value;
  EXPECT_EQ(undamped, viscous_time(inputs.species[0], inputs.species[0], *inputs.lubrication));

  inputs.contact_damping_ratio = 1.0;
  double expected = 1e300;
  for (const auto& [first, second] : {std::pair{inputs.species[0], inputs.species[0]},
                                      std::pair{inputs.species[0], inputs.species[1]},
                                      std::pair{inputs.species[1], inputs.species[1]}}) {
    const double reduced = first.mass * second.mass / (first.mass + second.mass);
    const double gamma = 2.0 * std::sqrt(reduced * 1e6);
    const double resistance = reduced / viscous_time(first, second, *inputs.lubrication);
    expected = std::min(expected, reduced / (resistance + gamma));
  }
  const Timescale damped = lubrication_time(model_timescales(inputs));
  EXPECT_NEAR(damped.value, expected, 1e-12 * expected);
  EXPECT_LT(damped.value, 0.6 * undamped);
  EXPECT_GT(damped.value, 0.4 * undamped);
  EXPECT_NE(damped.name.find("contact dashpot"), std::string::npos) << damped.name;

  // A fixed coefficient adds the same way.
  inputs.contact_damping_ratio = 0.0;
  inputs.contact_damping = 3.0;
  const double small = viscous_time(inputs.species[0], inputs.species[0], *inputs.lubrication);
  const double reduced = 0.5 * mass_of(0.5);
  EXPECT_NEAR(lubrication_time(model_timescales(inputs)).value, reduced / (reduced / small + 3.0), 1e-15);

  // A damping per unit mass adds its rate g to every pair's lubrication rate: the pair with the
  // shortest tau_v (here the small pair) stays the shortest, 1/(1/tau_v + g).
  inputs.contact_damping = 0.0;
  inputs.contact_damping_per_mass = 2000.0;
  const Timescale per_mass = lubrication_time(model_timescales(inputs));
  EXPECT_NEAR(per_mass.value, 1.0 / (1.0 / small + 2000.0), 1e-12 * per_mass.value);
  EXPECT_NE(per_mass.name.find("contact dashpot"), std::string::npos) << per_mass.name;
}

TEST(TimestepRule, ADampingPerMassGivesEveryPairTheDashpotTimeOneOverItsRate) {
  TimescaleInputs inputs;
  inputs.smallest_mass = std::numbers::pi / 6.0;
  inputs.smallest_diameter = 1.0;
  inputs.contact_stiffness = 1e4;
  inputs.contact_damping_per_mass = 1000.0;
  const std::vector<Timescale> scales = model_timescales(inputs);
  const auto dashpot = std::find_if(scales.begin(), scales.end(),
                                    [](const Timescale& scale) { return scale.key == "dashpot_time"; });
  ASSERT_NE(dashpot, scales.end());
  EXPECT_NEAR(dashpot->value, 1e-3, 1e-18);
  EXPECT_NE(dashpot->name.find("1/damping_per_mass"), std::string::npos) << dashpot->name;
  // 0.1 x 1e-3 is below t_c/50 = pi sqrt(pi/12/1e4)/50 = 3.2e-4, and sets the step.
  const TimestepChoice choice = choose_timestep(scales, std::nullopt, 1.0);
  EXPECT_NEAR(choice.timestep, 1e-4, 1e-19);
  EXPECT_EQ(choice.limiting_scale, dashpot->name);
}

TEST(TimestepRule, LubricationWithoutTheSpeciesIsAProgrammingError) {
  TimescaleInputs inputs;
  inputs.smallest_mass = 1.0;
  inputs.smallest_diameter = 1.0;
  inputs.lubrication = LubricationTimescaleInputs{1.0, 1e-3, false};
  EXPECT_THROW((void)model_timescales(inputs), std::invalid_argument);
}

// The damping of a contact in overlap, against hand-computed values. Two spheres d = 1,
// rho = 0.04 (St 0.04 at gdot = eta_f = 1): m = 0.04 pi/6 = 0.0209440, m_eff = 0.0104720.
TEST(OverlapDamping, TheLubricationAtHMinAloneGivesADampingRatioThatFallsAsOneOverRootK) {
  TimescaleInputs inputs;
  inputs.smallest_mass = 0.04 * std::numbers::pi / 6.0;
  inputs.smallest_diameter = 1.0;
  inputs.contact_stiffness = 1e8;
  // `normal` lubrication at gap_min 0.01: h_min = 0.005, S = 6 pi (a a/(a + a))^2/h_min
  // = 6 pi 0.0625/0.005 = 235.619; 2 sqrt(m_eff k_n) = 2 sqrt(1.04720e6) = 2046.6:
  // zeta = 0.115124, e = exp(-pi 0.115124/sqrt(1 - 0.115124^2)) = 0.6948.
  inputs.lubrication = LubricationTimescaleInputs{1.0, 0.01, false};
  inputs.species = {SphereSpecies{0.5, inputs.smallest_mass}};
  const auto stiff = overlap_damping(inputs);
  ASSERT_TRUE(stiff.has_value());
  EXPECT_NEAR(stiff->damping_ratio, 0.115124, 1e-5);
  EXPECT_NEAR(stiff->restitution, 0.6948, 1e-4);
  // 100x softer: 10x the damping ratio, overdamped, no rebound.
  inputs.contact_stiffness = 1e6;
  const auto soft = overlap_damping(inputs);
  ASSERT_TRUE(soft.has_value());
  EXPECT_NEAR(soft->damping_ratio, 1.15124, 1e-4);
  EXPECT_EQ(soft->restitution, 0.0);
}

TEST(OverlapDamping, ADashpotOfRestitutionEGivesEBackAndDragAddsItsRate) {
  TimescaleInputs inputs;
  inputs.smallest_mass = 0.04 * std::numbers::pi / 6.0;
  inputs.smallest_diameter = 1.0;
  inputs.contact_stiffness = 1e6;
  // restitution 0.5: zeta = -ln 0.5/sqrt(pi^2 + ln^2 0.5) = 0.215454 (docs/physics.md).
  inputs.contact_damping_ratio = 0.215454;
  const auto dashpot = overlap_damping(inputs);
  ASSERT_TRUE(dashpot.has_value());
  EXPECT_NEAR(dashpot->restitution, 0.5, 1e-5);
  // Drag at eta_f = 1 slows the relative velocity at 1/tau_drag = 3 pi d/m = 450.0: it adds
  // 450.0/(2 sqrt(k_n/m_eff)) = 450.0/(2 x 9772.0) = 0.023025 to zeta.
  inputs.drag_viscosity = 1.0;
  const auto with_drag = overlap_damping(inputs);
  ASSERT_TRUE(with_drag.has_value());
  EXPECT_NEAR(with_drag->damping_ratio - dashpot->damping_ratio, 0.023025, 1e-5);
  inputs.contact_stiffness.reset();
  EXPECT_FALSE(overlap_damping(inputs).has_value());
}

TEST(OverlapDamping, ADampingPerMassGivesZetaGRootMeffOverKOverTwo) {
  TimescaleInputs inputs;
  inputs.smallest_mass = 0.04 * std::numbers::pi / 6.0;
  inputs.smallest_diameter = 1.0;
  inputs.contact_stiffness = 1e6;
  // g = 4000: zeta = 4000 sqrt(0.0104720/1e6)/2 = 4000/(2 x 9772.05) = 0.204665,
  // e = exp(-pi 0.204665/sqrt(1 - 0.204665^2)) = 0.51847.
  inputs.contact_damping_per_mass = 4000.0;
  const auto dashpot = overlap_damping(inputs);
  ASSERT_TRUE(dashpot.has_value());
  EXPECT_NEAR(dashpot->damping_ratio, 0.204665, 1e-6);
  EXPECT_NEAR(dashpot->restitution, 0.51847, 1e-5);
}

TEST(TimestepRule, AnImplicitSqueezeLeavesTauVOutOfTheStep) {
  // d = 1 at rho = 1, k_n = 1e4, lubrication at gap_min = 1e-3. Explicit: auto 0.1 tau_v =
  // 1.2e-5. Implicit `normal`: tau_v is still listed but limits nothing, so t_c/50 sets the step
  // and nothing of the lubrication a fixed one. Implicit `full`: its explicit rest has a limit,
  // min(m_eff/Y^A, I/Y^C_11) at h_min, for equal spheres Y^A = pi eta a L and
  // Y^C_11 = (8/5) pi eta a^3 L (L = ln(1/gap_min)): m/(2 pi eta a L) and
  // 0.4 m a^2/((8/5) pi eta a^3 L) = m/(4 pi eta a L), the rotation.
  const double mass = 4.0 / 3.0 * std::numbers::pi * 0.125;
  TimescaleInputs inputs;
  inputs.smallest_mass = mass;
  inputs.smallest_diameter = 1.0;
  inputs.contact_stiffness = 1e4;
  inputs.species = {{0.5, mass}};
  inputs.shear_rate = 1.0;
  const double t_c = std::numbers::pi * std::sqrt(0.5 * mass / 1e4);
  const auto find = [](const std::vector<Timescale>& scales, const std::string& key) {
    return std::find_if(scales.begin(), scales.end(), [&](const Timescale& scale) { return scale.key == key; });
  };

  inputs.lubrication = LubricationTimescaleInputs{1.0, 1e-3, false, true};
  std::vector<Timescale> scales = model_timescales(inputs);
  const auto listed = find(scales, "lubrication_time");
  ASSERT_NE(listed, scales.end());
  EXPECT_NE(listed->name.find("not a limit"), std::string::npos) << listed->name;
  TimestepChoice choice = choose_timestep(scales, std::nullopt, 1.0);
  EXPECT_NEAR(choice.timestep, t_c / 50.0, 1e-15);
  ASSERT_TRUE(choice.stable_limit.has_value());
  EXPECT_NEAR(*choice.stable_limit, t_c / 10.0, 1e-15);

  // (Without the contact term, so that the rest's time sets the step.)
  inputs.contact_stiffness.reset();
  inputs.lubrication = LubricationTimescaleInputs{1.0, 1e-3, true, true};
  scales = model_timescales(inputs);
  const auto rest = find(scales, "lubrication_shear_time");
  ASSERT_NE(rest, scales.end());
  const double rotation = mass / (4.0 * std::numbers::pi * 0.5 * std::log(1e3));
  EXPECT_NEAR(rest->value, rotation, 1e-12 * rotation);
  choice = choose_timestep(scales, std::nullopt, 1.0);
  EXPECT_NEAR(choice.timestep, 0.1 * rotation, 1e-15);
  EXPECT_NEAR(*choice.stable_limit, 0.5 * rotation, 1e-15);

  // Lubrication alone, implicit `normal`: nothing limits, the flow time sets the step.
  TimescaleInputs alone;
  alone.smallest_mass = mass;
  alone.smallest_diameter = 1.0;
  alone.species = inputs.species;
  alone.shear_rate = 2.0;
  alone.lubrication = LubricationTimescaleInputs{1.0, 1e-3, false, true};
  choice = choose_timestep(model_timescales(alone), std::nullopt, 1.0);
  EXPECT_NEAR(choice.timestep, 1e-3 / 2.0, 1e-15);
}

}  // namespace
}  // namespace thicket::physics
