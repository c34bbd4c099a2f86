#pragma once
#include "thicket/physics/lees_edwards_box.hpp"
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
  void drift(ParticleSystem& particles, LeesEdwardsBox& box) const;

 private:
  double dt_;
  int threads_;
};

}  // namespace thicket::physics
