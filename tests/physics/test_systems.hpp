#pragma once
// Small systems shared by the physics tests.
#include <cstdint>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "thicket/physics/contact_force.hpp"
#include "thicket/physics/dem_module.hpp"
#include "thicket/physics/particle_system.hpp"
#include "thicket/physics/stokes_drag.hpp"

namespace thicket::physics::testing {

inline double unit_random(std::mt19937_64& engine) { return static_cast<double>(engine() >> 11) * 0x1.0p-53; }

// Two spheres of diameter 1 on the x axis, approaching each other at `speed` each.
inline std::vector<ParticleSeed> head_on_pair(double gap, double speed, const Vec3& centre) {
  const double half = 0.5 * (1.0 + gap);
  return {ParticleSeed{0, 1.0, centre - Vec3(half, 0, 0), Vec3(speed, 0, 0), Vec3::Zero()},
          ParticleSeed{1, 1.0, centre + Vec3(half, 0, 0), Vec3(-speed, 0, 0), Vec3::Zero()}};
}

inline std::vector<std::unique_ptr<ForceTerm>> contact_only(const ContactParameters& parameters) {
  std::vector<std::unique_ptr<ForceTerm>> terms;
  terms.push_back(std::make_unique<ContactForce>(parameters));
  return terms;
}

inline Vec3 total_momentum(const ParticleSystem& particles) {
  Vec3 p = Vec3::Zero();
  for (std::size_t k = 0; k < particles.size(); ++k) p += particles.mass[k] * particles.velocity[k];
  return p;
}

}  // namespace thicket::physics::testing
