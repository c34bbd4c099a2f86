#include "thicket/physics/particle_system.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

namespace thicket::physics {

void ParticleSystem::clear_forces() {
  std::fill(force.begin(), force.end(), Vec3::Zero());
  std::fill(torque.begin(), torque.end(), Vec3::Zero());
}

std::vector<double> distinct_diameters(std::span<const ParticleSeed> seeds) {
  std::vector<double> diameters;
  diameters.reserve(seeds.size());
  for (const auto& seed : seeds) diameters.push_back(seed.diameter);
  std::sort(diameters.begin(), diameters.end());
  diameters.erase(std::unique(diameters.begin(), diameters.end()), diameters.end());
  return diameters;
}

ParticleSystem make_particles(std::span<const ParticleSeed> seeds, double density) {
  if (!(density > 0.0)) throw std::invalid_argument("make_particles: density must be positive");
  const std::vector<double> diameters = distinct_diameters(seeds);
  if (diameters.size() > 256) {
    throw std::invalid_argument("make_particles: more than 256 distinct diameters (species are 8-bit)");
  }
  ParticleSystem p;
  const std::size_t n = seeds.size();
  p.id.reserve(n);
  p.species.reserve(n);
  p.radius.reserve(n);
  p.mass.reserve(n);
  p.inertia.reserve(n);
  p.position.reserve(n);
  p.velocity.reserve(n);
  p.angular_velocity.reserve(n);
  for (const auto& seed : seeds) {
    if (!(seed.diameter > 0.0)) throw std::invalid_argument("make_particles: diameters must be positive");
    const double a = 0.5 * seed.diameter;
    const double m = density * (4.0 / 3.0) * std::numbers::pi * a * a * a;
    const auto rank = std::lower_bound(diameters.begin(), diameters.end(), seed.diameter) - diameters.begin();
    p.id.push_back(seed.id);
    p.species.push_back(static_cast<std::uint8_t>(rank));
    p.radius.push_back(a);
    p.mass.push_back(m);
    p.inertia.push_back(0.4 * m * a * a);
    p.position.push_back(seed.position);
    p.velocity.push_back(seed.velocity);
    p.angular_velocity.push_back(seed.angular_velocity);
  }
  p.force.assign(n, Vec3::Zero());
  p.torque.assign(n, Vec3::Zero());
  return p;
}

}  // namespace thicket::physics
