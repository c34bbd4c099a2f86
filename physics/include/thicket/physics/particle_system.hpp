#pragma once
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"

namespace thicket::physics {

// What a particle starts with, before masses are assigned (from a packing, a scene list or a
// previous run's final state).
struct ParticleSeed {
  std::uint64_t id = 0;
  double diameter = 1.0;
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
};

// The particles' state, one array per quantity (structure of arrays), indexed 0..N-1.
// Velocities are lab-frame. Forces and torques hold the last evaluation.
struct ParticleSystem {
  std::vector<std::uint64_t> id;
  std::vector<std::uint8_t> species;  // 0 = smallest diameter, 1 = next, ...
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inertia;
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> force;
  std::vector<Vec3> torque;

  [[nodiscard]] std::size_t size() const { return id.size(); }
  void clear_forces();
};

// Solid spheres of density rho: m = rho (4/3) pi a^3, I = (2/5) m a^2. Species are the ranks
// of the distinct diameters (0 = smallest).
[[nodiscard]] ParticleSystem make_particles(std::span<const ParticleSeed> seeds, double density);

// The distinct diameters, ascending: species k has diameter species_diameters(...)[k].
[[nodiscard]] std::vector<double> distinct_diameters(std::span<const ParticleSeed> seeds);

}  // namespace thicket::physics
