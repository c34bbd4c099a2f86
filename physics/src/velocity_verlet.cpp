#include "thicket/physics/velocity_verlet.hpp"

#include <cmath>
#include <stdexcept>

namespace thicket::physics {

VelocityVerlet::VelocityVerlet(double timestep) : dt_(timestep) {
  if (!(timestep > 0.0) || !std::isfinite(timestep)) {
    throw std::invalid_argument("VelocityVerlet: the time step must be positive and finite");
  }
}

void VelocityVerlet::kick(ParticleSystem& particles) const {
  const double half = 0.5 * dt_;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    particles.velocity[k] += (half / particles.mass[k]) * particles.force[k];
    particles.angular_velocity[k] += (half / particles.inertia[k]) * particles.torque[k];
  }
}

void VelocityVerlet::drift(ParticleSystem& particles, LeesEdwardsBox& box) const {
  for (std::size_t k = 0; k < particles.size(); ++k) particles.position[k] += dt_ * particles.velocity[k];
  // The positions are now at t + dt, so the images are wrapped with Delta(t + dt).
  box.advance(dt_);
  for (std::size_t k = 0; k < particles.size(); ++k) box.wrap(particles.position[k], particles.velocity[k]);
}

}  // namespace thicket::physics
