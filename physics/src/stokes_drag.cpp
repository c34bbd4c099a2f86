#include "thicket/physics/stokes_drag.hpp"

#include <numbers>
#include <stdexcept>

#include "thicket/physics/pair_force_buffers.hpp"

namespace thicket::physics {

StokesDrag::StokesDrag(double viscosity) : viscosity_(viscosity) {
  if (!(viscosity > 0.0)) throw std::invalid_argument("StokesDrag: viscosity must be positive");
}

void StokesDrag::add_forces(const ForceContext& context, ParticleSystem& particles) {
  const double gdot = context.box.flow().shear_rate;
  const double spin_inf_z = context.box.flow().angular_velocity().z();
  constexpr double pi = std::numbers::pi;
  const std::size_t n = particles.size();
  const int threads = context.buffers ? context.buffers->threads() : 1;
  const double* radius = particles.radius.data();
  const Vec3* position = particles.position.data();
  const Vec3* velocity = particles.velocity.data();
  const Vec3* angular_velocity = particles.angular_velocity.data();
  Vec3* force = particles.force.data();
  Vec3* torque = particles.torque.data();
  // Each particle is independent: any split over threads gives the same numbers. The flow is
  // u = gdot y x_hat, omega_inf = -gdot/2 z_hat (SimpleShearFlow), written out per component.
#pragma omp parallel for num_threads(threads) schedule(static) if (n >= min_particles_per_parallel_loop)
  for (std::size_t k = 0; k < n; ++k) {
    const double d = 2.0 * radius[k];
    const double translation = 3.0 * pi * viscosity_ * d;
    const double rotation = pi * viscosity_ * d * d * d;
    force[k].x() -= translation * (velocity[k].x() - gdot * position[k].y());
    force[k].y() -= translation * velocity[k].y();
    force[k].z() -= translation * velocity[k].z();
    torque[k].x() -= rotation * angular_velocity[k].x();
    torque[k].y() -= rotation * angular_velocity[k].y();
    torque[k].z() -= rotation * (angular_velocity[k].z() - spin_inf_z);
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
