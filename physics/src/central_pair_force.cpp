#include "thicket/physics/central_pair_force.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "pair_ranges.hpp"

namespace thicket::physics {

CentralPairForce::CentralPairForce(double reach) : reach_(reach) {
  if (!(reach >= 0.0) || !std::isfinite(reach)) throw std::invalid_argument("CentralPairForce: reach must be finite and >= 0");
}

std::optional<Vec3> CentralPairForce::force_on_i(const PairFrame& frame, const ParticleSystem& particles, const NeighbourPair& pair,
                                                 Vec3& branch) const {
  const double a_i = particles.radius[pair.i];
  const double a_j = particles.radius[pair.j];
  branch = frame.separation(particles.position[pair.i], particles.position[pair.j], pair.image);
  const double distance = branch.norm();
  const double gap = distance - a_i - a_j;
  if (gap >= reach_ || !(distance > 0.0)) return std::nullopt;
  return (-magnitude(gap, a_i, a_j) / distance) * branch;
}

void CentralPairForce::add_forces(const ForceContext& context, ParticleSystem& particles) {
  const PairFrame frame = context.pair_frame();
  for_pair_ranges(context, particles, [&](int, std::size_t begin, std::size_t end, Vec3* force, Vec3*) {
    Vec3 branch;
    for (std::size_t p = begin; p < end; ++p) {
      const NeighbourPair& pair = context.pairs[p];
      const std::optional<Vec3> on_i = force_on_i(frame, particles, pair, branch);
      if (!on_i) continue;
      force[pair.i] += *on_i;
      force[pair.j] -= *on_i;
    }
  });
}

void CentralPairForce::add_stress(const ForceContext& context, const ParticleSystem& particles,
                                  StressParts& stress) const {
  // The forces of the last add_forces follow from the positions, which have not moved since.
  const PairFrame frame = context.pair_frame();
  Mat3 sum = Mat3::Zero();
  Vec3 branch;
  for (const NeighbourPair& pair : context.pairs) {
    if (const std::optional<Vec3> on_i = force_on_i(frame, particles, pair, branch)) sum += branch * on_i->transpose();
  }
  stress.other_term(name()) += 0.5 * (sum + sum.transpose()) / context.box.volume();
}

}  // namespace thicket::physics
