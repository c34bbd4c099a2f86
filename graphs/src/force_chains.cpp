#include "thicket/graphs/force_chains.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numbers>
#include <numeric>
#include <optional>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace thicket::graphs {
namespace {

// A contact seen from one of its grains: the unit branch direction towards the other grain.
struct Link {
  std::size_t other = 0;
  Vec3 direction = Vec3::Zero();
};

std::size_t other_end(const ForceNetwork& network, const ForceNetwork::edge_descriptor& edge, std::size_t grain) {
  const std::size_t source = boost::source(edge, network);
  return source == grain ? boost::target(edge, network) : source;
}

// n_ic: the branch points from from_grain to the other grain, so it is reversed for the other.
Vec3 unit_branch_from(const Contact& contact, std::size_t grain) {
  const Vec3 n = contact.branch.normalized();
  return grain == contact.from_grain ? n : Vec3(-n);
}

void validate(const ForceChainParameters& p) {
  if (!(p.stress_factor >= 0.0)) throw std::invalid_argument("force chains: stress_factor must be >= 0");
  if (!(p.angle_degrees > 0.0 && p.angle_degrees <= 90.0)) {
    throw std::invalid_argument("force chains: angle_degrees must be in (0, 90]");
  }
  if (p.min_length < 2) throw std::invalid_argument("force chains: min_length must be >= 2");
}

// The links of each highly stressed grain: contacts to highly stressed grains whose branch lies
// within the angle of both major principal directions (Peters et al. 2005, Sec. III).
std::vector<std::vector<Link>> chain_links(const ForceNetwork& network, const std::vector<PrincipalStress>& stresses,
                                           const std::vector<bool>& highly_stressed, double min_abs_cos) {
  std::vector<std::vector<Link>> links(boost::num_vertices(network));
  for (auto [e, end] = boost::edges(network); e != end; ++e) {
    const std::size_t i = boost::source(*e, network);
    const std::size_t j = boost::target(*e, network);
    const Contact& contact = network[*e];
    if (i == j || !highly_stressed[i] || !highly_stressed[j] || contact.branch.squaredNorm() == 0.0) continue;
    const Vec3 n_ij = unit_branch_from(contact, i);
    if (std::abs(n_ij.dot(stresses[i].direction)) < min_abs_cos) continue;
    if (std::abs(n_ij.dot(stresses[j].direction)) < min_abs_cos) continue;
    links[i].push_back({j, n_ij});
    links[j].push_back({i, Vec3(-n_ij)});
  }
  return links;
}

// The best-aligned free linked neighbour of `grain` ahead along `heading` (d_grain oriented
// away from the chain), if any.
std::optional<Link> next_grain(const std::vector<Link>& candidates, const Vec3& heading,
                               const std::vector<bool>& taken) {
  std::optional<Link> best;
  double best_cos = 0.0;
  for (const Link& link : candidates) {
    if (taken[link.other]) continue;
    const double c = link.direction.dot(heading);
    if (c > best_cos) {
      best_cos = c;
      best = link;
    }
  }
  return best;
}

}  // namespace

std::vector<PrincipalStress> major_principal_stresses(const ForceNetwork& network) {
  const std::size_t n = boost::num_vertices(network);
  std::vector<PrincipalStress> stresses(n);
  for (std::size_t i = 0; i < n; ++i) {
    Mat3 s = Mat3::Zero();
    const double radius = network[i].radius;
    for (auto [e, end] = boost::out_edges(i, network); e != end; ++e) {
      const Contact& contact = network[*e];
      if (other_end(network, *e, i) == i || contact.branch.squaredNorm() == 0.0) continue;
      const Vec3 n_ic = unit_branch_from(contact, i);
      const Vec3 l_ic = radius * n_ic;  // centre to contact point
      // The force on i: normal repulsion pushes i away from j; the tangential force is stored
      // as acting on from_grain, so the other grain feels its reaction.
      const Vec3 tangential = i == contact.from_grain ? contact.tangential_force : Vec3(-contact.tangential_force);
      const Vec3 f_ic = -contact.normal_force * n_ic + tangential;
      const Mat3 lf = l_ic * f_ic.transpose();
      s += 0.5 * (lf + lf.transpose());
    }
    const Eigen::SelfAdjointEigenSolver<Mat3> solver(s);
    // Eigenvalues come in increasing order: the first is the most compressive.
    const double sigma_1 = solver.eigenvalues()(0);
    if (sigma_1 < 0.0) stresses[i] = {-sigma_1, solver.eigenvectors().col(0).normalized()};
  }
  return stresses;
}

ForceChains find_force_chains(const ForceNetwork& network, const ForceChainParameters& parameters) {
  validate(parameters);
  const std::size_t n = boost::num_vertices(network);
  const std::vector<PrincipalStress> stresses = major_principal_stresses(network);

  double total = 0.0;
  std::size_t in_contact = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (boost::out_degree(i, network) == 0) continue;
    total += stresses[i].magnitude;
    ++in_contact;
  }
  const double threshold = in_contact == 0 ? 0.0 : parameters.stress_factor * total / static_cast<double>(in_contact);
  std::vector<bool> highly_stressed(n, false);
  for (std::size_t i = 0; i < n; ++i) highly_stressed[i] = stresses[i].magnitude > threshold;

  const double min_abs_cos = std::cos(parameters.angle_degrees * std::numbers::pi / 180.0);
  const std::vector<std::vector<Link>> links = chain_links(network, stresses, highly_stressed, min_abs_cos);

  std::vector<std::size_t> seeds(n);
  std::iota(seeds.begin(), seeds.end(), std::size_t{0});
  std::stable_sort(seeds.begin(), seeds.end(),
                   [&](std::size_t a, std::size_t b) { return stresses[a].magnitude > stresses[b].magnitude; });

  ForceChains result;
  std::vector<bool> in_a_chain(n, false);
  for (const std::size_t seed : seeds) {
    if (!highly_stressed[seed] || in_a_chain[seed] || links[seed].empty()) continue;
    std::deque<std::size_t> chain{seed};
    in_a_chain[seed] = true;  // tentatively, so that the chain cannot run into itself
    // Grow along +d_seed at the back and -d_seed at the front; each further step heads along the
    // end grain's own d, oriented to continue the step that reached it.
    for (const double sense : {1.0, -1.0}) {
      std::size_t end_grain = seed;
      Vec3 heading = sense * stresses[seed].direction;
      while (const std::optional<Link> step = next_grain(links[end_grain], heading, in_a_chain)) {
        end_grain = step->other;
        in_a_chain[end_grain] = true;
        if (sense > 0.0) chain.push_back(end_grain);
        else chain.push_front(end_grain);
        const Vec3& d = stresses[end_grain].direction;
        heading = d.dot(step->direction) >= 0.0 ? d : Vec3(-d);
      }
    }
    if (chain.size() < parameters.min_length) {
      // Too short: its grains stay free for later chains.
      for (const std::size_t grain : chain) in_a_chain[grain] = false;
      continue;
    }
    result.chains.emplace_back(chain.begin(), chain.end());
  }

  for (const auto& chain : result.chains) {
    result.grains_in_chains += chain.size();
    result.longest = std::max(result.longest, chain.size());
  }
  if (!result.chains.empty()) {
    result.mean_length = static_cast<double>(result.grains_in_chains) / static_cast<double>(result.chains.size());
  }
  return result;
}

}  // namespace thicket::graphs
