#pragma once
#include <algorithm>
#include <cstddef>
#include <span>
#include <stdexcept>

#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/pair_force_buffers.hpp"  // min_particles_per_parallel_loop
#include "thicket/physics/particle_system.hpp"

namespace thicket::physics {

// Velocity Verlet for translation and rotation (Allen & Tildesley, ch. 3), one step being
//   kick:  v += (F/m) dt/2,  omega += (T/I) dt/2
//   drift: x += v dt, Delta += gdot Ly dt (the positions are not wrapped: the module wraps
//          them at neighbour-list builds, see NeighbourList)
//   (forces at the new positions, with the half-step velocities for velocity-dependent terms)
//   kick:  v += (F/m) dt/2,  omega += (T/I) dt/2.
// Spheres need no orientation, so rotation is only the angular-velocity kicks.
class VelocityVerlet {
 public:
  // `threads`: OpenMP threads of the per-particle loops (each particle is independent).
  explicit VelocityVerlet(double timestep, int threads = 1);

  [[nodiscard]] double timestep() const { return dt_; }
  // Between steps only (an adaptive run): the next kick-drift-kick uses the new size.
  void set_timestep(double timestep);
  void kick(ParticleSystem& particles) const;
  // The same kick with forces and torques held apart from the particles' (a multiple-time-step
  // run's once-per-step terms).
  void kick(ParticleSystem& particles, std::span<const Vec3> force, std::span<const Vec3> torque) const;
  void drift(ParticleSystem& particles, LeesEdwardsBox& box) const;
  // The step's first kick and its drift in one pass over the particles, calling
  // between(k) for each particle after its kick and before its drift (with the half-step
  // velocity at the position before the drift); `between` returns a number whose largest over
  // the particles is returned (e.g. the neighbour list's displacements). Bitwise the same as
  // kick(), a loop of between(k), drift(): each particle's operations are the same, in the same
  // order, and a maximum does not depend on the order of the particles. In the header so that
  // `between` is inlined.
  template <class Between>
  double kick_and_drift(ParticleSystem& particles, LeesEdwardsBox& box, Between&& between) const;
  // The step's last kick (with the given forces and torques) and a measure of each particle
  // after its kick in one pass: returns the largest measure(k), NaN if any is NaN (e.g. the
  // blow-up guard's step_fraction_sq_or_nan). Bitwise the same kick as kick(particles, force,
  // torque).
  template <class Measure>
  double kick_and_measure(ParticleSystem& particles, std::span<const Vec3> force, std::span<const Vec3> torque,
                          Measure&& measure) const;

  // One particle's kick and drift (the formulas of the loops above).
  static void kick_one(Vec3& velocity, Vec3& angular_velocity, const Vec3& force, const Vec3& torque, double mass,
                       double inertia, double half_step) {
    velocity += (half_step / mass) * force;
    angular_velocity += (half_step / inertia) * torque;
  }
  static void drift_one(Vec3& position, const Vec3& velocity, double dt) { position += dt * velocity; }

 private:
  double dt_;
  int threads_;
};

template <class Between>
double VelocityVerlet::kick_and_drift(ParticleSystem& particles, LeesEdwardsBox& box, Between&& between) const {
  const double half = 0.5 * dt_;
  const std::size_t n = particles.size();
  Vec3* position = particles.position.data();
  Vec3* velocity = particles.velocity.data();
  Vec3* angular_velocity = particles.angular_velocity.data();
  const Vec3* force = particles.force.data();
  const Vec3* torque = particles.torque.data();
  const double* mass = particles.mass.data();
  const double* inertia = particles.inertia.data();
  double largest = 0.0;
  // Parallel where it is compiled with OpenMP (the physics library); a serial loop elsewhere
  // (a test or a plugin including this header) gives the same result.
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(max : largest) \
    if (n >= min_particles_per_parallel_loop)
#endif
  for (std::size_t k = 0; k < n; ++k) {
    kick_one(velocity[k], angular_velocity[k], force[k], torque[k], mass[k], inertia[k], half);
    largest = std::max(largest, between(k));
    drift_one(position[k], velocity[k], dt_);
  }
  box.advance(dt_);
  return largest;
}

template <class Measure>
double VelocityVerlet::kick_and_measure(ParticleSystem& particles, std::span<const Vec3> forces,
                                        std::span<const Vec3> torques, Measure&& measure) const {
  const double half = 0.5 * dt_;
  const std::size_t n = particles.size();
  if (forces.size() != n || torques.size() != n) {
    throw std::invalid_argument("VelocityVerlet: a kick needs a force and a torque for every particle");
  }
  Vec3* velocity = particles.velocity.data();
  Vec3* angular_velocity = particles.angular_velocity.data();
  const Vec3* force = forces.data();
  const Vec3* torque = torques.data();
  const double* mass = particles.mass.data();
  const double* inertia = particles.inertia.data();
  double largest = 0.0;
  // A NaN measure is lost by the maximum and kept by the sum (0 * NaN is NaN).
  double poison = 0.0;
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads_) schedule(static) reduction(max : largest) reduction(+ : poison) \
    if (n >= min_particles_per_parallel_loop)
#endif
  for (std::size_t k = 0; k < n; ++k) {
    kick_one(velocity[k], angular_velocity[k], force[k], torque[k], mass[k], inertia[k], half);
    const double value = measure(k);
    largest = std::max(largest, value);
    poison += value * 0.0;
  }
  return largest + poison;
}

}  // namespace thicket::physics
