#include "thicket/physics/velocity_verlet.hpp"

#include <cmath>
#include <stdexcept>

#include "thicket/physics/pair_force_buffers.hpp"  // min_particles_per_parallel_loop

namespace thicket::physics {

VelocityVerlet::VelocityVerlet(double timestep, int threads) : dt_(timestep), threads_(threads) {
  set_timestep(timestep);
  if (threads < 1) throw std::invalid_argument("VelocityVerlet: at least one thread");
}

void VelocityVerlet::set_timestep(double timestep) {
  if (!(timestep > 0.0) || !std::isfinite(timestep)) {
    throw std::invalid_argument("VelocityVerlet: the time step must be positive and finite");
  }
  dt_ = timestep;
}

void VelocityVerlet::kick(ParticleSystem& particles) const { kick(particles, particles.force, particles.torque); }

void VelocityVerlet::kick(ParticleSystem& particles, std::span<const Vec3> forces, std::span<const Vec3> torques) const {
  // The last kick's loop with nothing measured: one loop for both.
  kick_and_measure(particles, forces, torques, [](std::size_t) { return 0.0; });
}

void VelocityVerlet::drift(ParticleSystem& particles, LeesEdwardsBox& box) const {
  const std::size_t n = particles.size();
  Vec3* position = particles.position.data();
  const Vec3* velocity = particles.velocity.data();
#pragma omp parallel for num_threads(threads_) schedule(static) if (n >= min_particles_per_parallel_loop)
  for (std::size_t k = 0; k < n; ++k) drift_one(position[k], velocity[k], dt_);
  box.advance(dt_);
}

}  // namespace thicket::physics
