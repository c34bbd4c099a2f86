#pragma once
#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/particle_system.hpp"

namespace thicket::physics {

// Velocity Verlet for translation and rotation (Allen & Tildesley, ch. 3), one step being
//   kick:  v += (F/m) dt/2,  omega += (T/I) dt/2
//   drift: x += v dt, Delta += gdot Ly dt, wrap through the Lees-Edwards boundaries
//   (forces at the new positions, with the half-step velocities for velocity-dependent terms)
//   kick:  v += (F/m) dt/2,  omega += (T/I) dt/2.
// Spheres need no orientation, so rotation is only the angular-velocity kicks.
class VelocityVerlet {
 public:
  explicit VelocityVerlet(double timestep);

  [[nodiscard]] double timestep() const { return dt_; }
  void kick(ParticleSystem& particles) const;
  void drift(ParticleSystem& particles, LeesEdwardsBox& box) const;

 private:
  double dt_;
};

}  // namespace thicket::physics
