#include "thicket/physics/central_pair_force.hpp"

#include <cmath>
#include <stdexcept>

#include "pair_ranges.hpp"

namespace thicket::physics {

CentralPairForce::CentralPairForce(double reach) : reach_(reach) {
  if (!(reach >= 0.0) || !std::isfinite(reach)) throw std::invalid_argument("CentralPairForce: reach must be finite and >= 0");
}

void CentralPairForce::add_forces(const ForceContext& context, ParticleSystem& particles) {
  const PairFrame frame = context.pair_frame();
  for_pair_ranges(context, particles, [&](int, std::size_t begin, std::size_t end, Vec3* force, Vec3*) {
    for (std::size_t p = begin; p < end; ++p) {
      const NeighbourPair& pair = context.pairs[p];
      const double a_i = particles.radius[pair.i];
      const double a_j = particles.radius[pair.j];
      const Vec3 branch = frame.separation(particles.position[pair.i], particles.position[pair.j], pair.image);
      const double distance = branch.norm();
      const double gap = distance - a_i - a_j;
      if (gap >= reach_ || !(distance > 0.0)) continue;
      const Vec3 on_i = (-magnitude(gap, a_i, a_j) / distance) * branch;
      force[pair.i] += on_i;
      force[pair.j] -= on_i;
    }
  });
}

void CentralPairForce::add_stress(const ForceContext& context, const ParticleSystem& particles,
                                  StressParts& stress) const {
  // The forces of the last add_forces follow from the positions, which have not moved since.
  const PairFrame frame = context.pair_frame();
  Mat3 sum = Mat3::Zero();
  for (const NeighbourPair& pair : context.pairs) {
    const double a_i = particles.radius[pair.i];
    const double a_j = particles.radius[pair.j];
    const Vec3 branch = frame.separation(particles.position[pair.i], particles.position[pair.j], pair.image);
    const double distance = branch.norm();
    const double gap = distance - a_i - a_j;
    if (gap >= reach_ || !(distance > 0.0)) continue;
    const Vec3 on_i = (-magnitude(gap, a_i, a_j) / distance) * branch;
    sum += branch * on_i.transpose();
  }
  stress.other_term(name()) += 0.5 * (sum + sum.transpose()) / context.box.volume();
}

}  // namespace thicket::physics
