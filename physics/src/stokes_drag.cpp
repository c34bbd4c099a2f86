#include "thicket/physics/stokes_drag.hpp"

#include <numbers>
#include <stdexcept>

#include "thicket/physics/pair_force_buffers.hpp"

namespace thicket::physics {

StokesDrag::StokesDrag(double viscosity) : viscosity_(viscosity) {
  if (!(viscosity > 0.0)) throw std::invalid_argument("StokesDrag: viscosity must be positive");
}

void StokesDrag::add_forces(const ForceContext& context, ParticleSystem& particles) {
  const SimpleShearFlow flow = context.box.flow();
  const Vec3 omega_inf = flow.angular_velocity();
  constexpr double pi = std::numbers::pi;
  const std::size_t n = particles.size();
  const int threads = context.buffers ? context.buffers->threads() : 1;
  // Each particle is independent: any split over threads gives the same numbers.
#pragma omp parallel for num_threads(threads) schedule(static) if (n >= min_pairs_per_parallel_loop)
  for (std::size_t k = 0; k < n; ++k) {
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
