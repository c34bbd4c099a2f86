#include "thicket/graphs/force_chains.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "hand_made_network.hpp"

namespace thicket::graphs {
namespace {

using testing::network_of;

// Unit-radius grains (hand_made_network.hpp), so touching centres are 2 apart.
ContactRecord contact(std::uint32_t i, std::uint32_t j, const Vec3& branch, double normal, const Vec3& tangential = Vec3::Zero()) {
  return {.i = i, .j = j, .branch = branch, .normal_contact = normal, .tangential = tangential};
}

// Grains first..first+count-1 in a line along x, each contact pushing with force `normal`.
void add_line(std::vector<ContactRecord>& contacts, std::uint32_t first, std::uint32_t count, double normal) {
  for (std::uint32_t k = first; k + 1 < first + count; ++k) contacts.push_back(contact(k, k + 1, Vec3(2, 0, 0), normal));
}

// A straight line of 7 equal grains compressed along x with unit forces. By hand (a = 1): each of
// the 5 inner grains has s = -2 x x^T (|sigma_1| = 2 along x), the two end grains, pushed from one
// side only, s = -x x^T (|sigma_1| = 1); the mean 12/7 lies between, so the inner 5 are the chain.
std::vector<ContactRecord> line_of_seven() {
  std::vector<ContactRecord> contacts;
  add_line(contacts, 0, 7, 1.0);
  return contacts;
}

std::vector<std::size_t> sorted(std::vector<std::size_t> grains) {
  std::sort(grains.begin(), grains.end());
  return grains;
}

// Consecutive grains of a chain are in contact (the chain is a path, not just a set).
bool is_path(const ForceNetwork& network, const std::vector<std::size_t>& chain) {
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    if (!boost::edge(chain[k], chain[k + 1], network).second) return false;
  }
  return true;
}

TEST(ForceChains, PrincipalStressOfAStraightLineByHand) {
  const std::vector<PrincipalStress> s = major_principal_stresses(network_of(7, line_of_seven()));
  ASSERT_EQ(s.size(), 7u);
  EXPECT_NEAR(s[0].magnitude, 1.0, 1e-12);
  EXPECT_NEAR(s[6].magnitude, 1.0, 1e-12);
  for (std::size_t k = 1; k < 6; ++k) {
    EXPECT_NEAR(s[k].magnitude, 2.0, 1e-12) << k;
    EXPECT_NEAR(std::abs(s[k].direction.x()), 1.0, 1e-12) << k;
  }
}

// One contact 0-1 along x with normal force N and tangential force t along y on grain 0. Both
// grains then have s = a [[-N, t/2], [t/2, 0]] in the x-y plane (the reaction -t on grain 1 and
// its reversed branch give the same tensor), with sigma_1 = -N/2 - sqrt(N^2 + t^2)/2 and
// eigenvector (sigma_1, t/2). A wrong sign for the reaction would mirror grain 1's direction.
TEST(ForceChains, TangentialForceEntersWithTheReactionOnTheOtherGrain) {
  const double normal = 2.0;
  const double tangential = 1.0;
  const ForceNetwork network = network_of(2, {contact(0, 1, Vec3(2, 0, 0), normal, Vec3(0, tangential, 0))});
  const std::vector<PrincipalStress> s = major_principal_stresses(network);
  const double sigma_1 = -normal / 2 - std::sqrt(normal * normal + tangential * tangential) / 2;
  const Vec3 expected = Vec3(sigma_1, tangential / 2, 0).normalized();
  for (std::size_t grain = 0; grain < 2; ++grain) {
    EXPECT_NEAR(s[grain].magnitude, -sigma_1, 1e-12) << grain;
    EXPECT_NEAR(std::abs(s[grain].direction.dot(expected)), 1.0, 1e-12) << grain;
  }
}

TEST(ForceChains, StraightLineIsOneChainOfItsInnerGrains) {
  const ForceNetwork network = network_of(7, line_of_seven());
  const ForceChains chains = find_force_chains(network);
  ASSERT_EQ(chains.chains.size(), 1u);
  EXPECT_EQ(sorted(chains.chains[0]), (std::vector<std::size_t>{1, 2, 3, 4, 5}));
  EXPECT_TRUE(is_path(network, chains.chains[0]));
  EXPECT_EQ(chains.grains_in_chains, 5u);
  EXPECT_EQ(chains.longest, 5u);
  EXPECT_DOUBLE_EQ(chains.mean_length, 5.0);
}

// Threshold 0.5 * 12/7 = 6/7 < 1: the end grains become highly stressed and join the chain.
TEST(ForceChains, StressFactorMovesTheThreshold) {
  const ForceNetwork network = network_of(7, line_of_seven());
  const ForceChains chains = find_force_chains(network, {.stress_factor = 0.5});
  ASSERT_EQ(chains.chains.size(), 1u);
  EXPECT_EQ(chains.chains[0].size(), 7u);
  EXPECT_TRUE(is_path(network, chains.chains[0]));
}

// Grain 7 presses on the middle grain 3 along y with force 0.1: grain 3 keeps sigma_1 = -2 along
// x (its y eigenvalue is -0.1), grain 7 has |sigma_1| = 0.1, below the mean 12.1/8.
TEST(ForceChains, WeakSideContactDoesNotJoinTheChain) {
  std::vector<ContactRecord> contacts = line_of_seven();
  contacts.push_back(contact(3, 7, Vec3(0, 2, 0), 0.1));
  const ForceNetwork network = network_of(8, contacts);
  const ForceChains chains = find_force_chains(network);
  ASSERT_EQ(chains.chains.size(), 1u);
  EXPECT_EQ(sorted(chains.chains[0]), (std::vector<std::size_t>{1, 2, 3, 4, 5}));
  EXPECT_TRUE(is_path(network, chains.chains[0]));
}

// A zig-zag of 7 grains whose branches alternate at +30 and -30 degrees to x, unit forces. An
// inner grain has s = -2 diag(cos^2 30, sin^2 30): d = x, |sigma_1| = 1.5 > mean 9.5/7, and
// every branch is 30 degrees off d. So links exist at 45 degrees and none at 25 degrees.
TEST(ForceChains, AngleDecidesAZigZag) {
  const double half_bend = 30.0 * std::numbers::pi / 180.0;
  std::vector<ContactRecord> contacts;
  for (std::uint32_t k = 0; k < 6; ++k) {
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    contacts.push_back(contact(k, k + 1, 2.0 * Vec3(std::cos(half_bend), sign * std::sin(half_bend), 0), 1.0));
  }
  const ForceNetwork network = network_of(7, contacts);
  const std::vector<PrincipalStress> s = major_principal_stresses(network);
  EXPECT_NEAR(s[3].magnitude, 2.0 * std::pow(std::cos(half_bend), 2), 1e-12);

  EXPECT_TRUE(find_force_chains(network, {.angle_degrees = 25.0}).chains.empty());
  const ForceChains wide = find_force_chains(network, {.angle_degrees = 45.0});
  ASSERT_EQ(wide.chains.size(), 1u);
  EXPECT_EQ(sorted(wide.chains[0]), (std::vector<std::size_t>{1, 2, 3, 4, 5}));
  EXPECT_TRUE(is_path(network, wide.chains[0]));
}

// Two lines of 7 (grains 0-6 and 7-13) side by side, touching across with weak y contacts (0.1).
// Each grain keeps d = x; the cross contacts are 90 degrees off d, so they never link the lines.
TEST(ForceChains, ParallelLinesAreTwoChains) {
  std::vector<ContactRecord> contacts;
  add_line(contacts, 0, 7, 1.0);
  add_line(contacts, 7, 7, 1.0);
  for (std::uint32_t k = 0; k < 7; ++k) contacts.push_back(contact(k, k + 7, Vec3(0, 2, 0), 0.1));
  const ForceNetwork network = network_of(14, contacts);
  const ForceChains chains = find_force_chains(network);
  ASSERT_EQ(chains.chains.size(), 2u);
  std::vector<std::vector<std::size_t>> found{sorted(chains.chains[0]), sorted(chains.chains[1])};
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found[0], (std::vector<std::size_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(found[1], (std::vector<std::size_t>{8, 9, 10, 11, 12}));
  EXPECT_EQ(chains.grains_in_chains, 10u);
  EXPECT_DOUBLE_EQ(chains.mean_length, 5.0);
}

// A strongly loaded pair 0-1 (|sigma_1| = 1) beside a weak pair 2-3 (0.1): mean 0.55, so 0 and 1
// are highly stressed and linked, but two grains are a chain only when min_length allows it.
TEST(ForceChains, PairIsNoChainOfThree) {
  const ForceNetwork network = network_of(4, {contact(0, 1, Vec3(2, 0, 0), 1.0), contact(2, 3, Vec3(2, 0, 0), 0.1)});
  EXPECT_TRUE(find_force_chains(network).chains.empty());
  const ForceChains pairs = find_force_chains(network, {.min_length = 2});
  ASSERT_EQ(pairs.chains.size(), 1u);
  EXPECT_EQ(sorted(pairs.chains[0]), (std::vector<std::size_t>{0, 1}));
}

TEST(ForceChains, EmptyNetworkHasNoChains) {
  const ForceChains chains = find_force_chains(ForceNetwork(3));
  EXPECT_TRUE(chains.chains.empty());
  EXPECT_EQ(chains.longest, 0u);
  EXPECT_DOUBLE_EQ(chains.mean_length, 0.0);
}

TEST(ForceChains, RejectsBadParameters) {
  const ForceNetwork network = network_of(7, line_of_seven());
  EXPECT_THROW((void)find_force_chains(network, {.stress_factor = -1.0}), std::invalid_argument);
  EXPECT_THROW((void)find_force_chains(network, {.angle_degrees = 0.0}), std::invalid_argument);
  EXPECT_THROW((void)find_force_chains(network, {.angle_degrees = 120.0}), std::invalid_argument);
  EXPECT_THROW((void)find_force_chains(network, {.min_length = 1}), std::invalid_argument);
}

}  // namespace
}  // namespace thicket::graphs
