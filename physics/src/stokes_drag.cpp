#include "thicket/physics/stokes_drag.hpp"

#include <numbers>
#include <stdexcept>

namespace thicket::physics {

StokesDrag::StokesDrag(double viscosity) : viscosity_(viscosity) {
  if (!(viscosity > 0.0)) throw std::invalid_argument("StokesDrag: viscosity must be positive");
}

void StokesDrag::add_forces(const ForceContext& context, ParticleSystem& particles) {
  const SimpleShearFlow flow = context.box.flow();
  const Vec3 omega_inf = flow.angular_velocity();
  constexpr double pi = std::numbers::pi;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const double d = 2.0 * particles.radius[k];
    particles.force[k] -= 3.0 * pi * viscosity_ * d * (particles.velocity[k] - flow.velocity_at(particles.position[k]));
    particles.torque[k] -= pi * viscosity_ * d * d * d * (particles.angular_velocity[k] - omega_inf);
  }
}

void StokesDrag::add_stress(const ForceContext& context, const ParticleSystem& particles,
                            StressParts& stress) const {
  // The drag's stress is the isolated-particle stresslet, which the module adds once for any
  // hydrodynamic scene (fluid_stress.hpp).
  (void)context;
  (void)particles;
  (void)stress;
}

}  // namespace thicket::physics
