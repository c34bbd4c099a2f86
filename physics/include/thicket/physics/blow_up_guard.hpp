#pragma once
#include <cstdint>

#include "thicket/framework/clock.hpp"
#include "thicket/physics/particle_system.hpp"
#include "thicket/physics/simple_shear_flow.hpp"

namespace thicket::physics {

// When a run is declared blown up (docs/physics.md of the project, "Blow-up protection").
struct BlowUpBounds {
  // An overlap beyond this fraction of the smaller diameter: ten times the 1% a hard-sphere
  // run should stay below, so it is no longer the model the run claims to be.
  double max_overlap_fraction = 0.1;
  // A step moving a particle, relative to the imposed flow, by more than this fraction of
  // its diameter: the time step no longer resolves the motion.
  double max_step_fraction = 0.1;
};

// max_k |v_k - u_inf(x_k)| dt / d_k, the largest motion of one step relative to the imposed
// flow in diameters; NaN if any position, velocity or angular velocity is not finite.
[[nodiscard]] double largest_step_fraction(const ParticleSystem& particles, const SimpleShearFlow& flow, double dt,
                                           int threads = 1);

// Checks the state after a step, cheaply, and throws thicket::SimulationError naming the
// step, the strain, the particle id(s), the value and the parameter to change.
class BlowUpGuard {
 public:
  BlowUpGuard(const BlowUpBounds& bounds, const Clock& clock) : bounds_(bounds), clock_(clock) {}

  // Non-finite positions or velocities, and the step displacement |v - u_inf(x)| dt; the
  // cheap first pass runs on `threads` threads. Returns the largest |v - u_inf(x)| dt / d
  // (the adaptive time step's measure of the motion).
  double check_particles(const ParticleSystem& particles, const SimpleShearFlow& flow, double dt,
                       int threads = 1) const;
  void check_overlap(std::uint64_t id_i, std::uint64_t id_j, double overlap, double smaller_diameter) const;

 private:
  [[noreturn]] void fail(const std::string& what) const;
  BlowUpBounds bounds_;
  Clock clock_;
};

}  // namespace thicket::physics
