#pragma once
#include <cstdint>
#include <string>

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

// One particle's (|v - u_inf(x)| dt / d)^2, NaN if any of its position, velocity or angular
// velocity is not finite (0 * inf is NaN: no branch per particle). Inline, so that a pass
// over the particles doing something else as well (VelocityVerlet::kick_and_measure) adds it
// at the cost of its arithmetic only.
[[nodiscard]] inline double step_fraction_sq_or_nan(const Vec3& x, const Vec3& v, const Vec3& w, double radius,
                                                    double shear_rate, double dt_sq) {
  const double cx = v.x() - shear_rate * x.y();
  const double step_sq = (cx * cx + v.y() * v.y() + v.z() * v.z()) * dt_sq;
  const double d = 2.0 * radius;
  const double poison = (x.x() + x.y() + x.z() + v.x() + v.y() + v.z() + w.x() + w.y() + w.z()) * 0.0;
  return step_sq / (d * d) + poison;
}

// max_k |v_k - u_inf(x_k)| dt / d_k, the largest motion of one step relative to the imposed
// flow in diameters; NaN if any position, velocity or angular velocity is not finite.
[[nodiscard]] double largest_step_fraction(const ParticleSystem& particles, const SimpleShearFlow& flow, double dt,
                                           int threads = 1);

// Checks the state after a step, cheaply, and throws thicket::SimulationError naming the
// step, the strain, the particle id(s), the value and the parameter to change.
class BlowUpGuard {
 public:
  BlowUpGuard(const BlowUpBounds& bounds, const Clock& clock) : bounds_(bounds), clock_(clock) {}

  // Non-finite positions or velocities, and the step displacement |v - u_inf(x)| dt, given
  // the cheap pass's result (largest_step_fraction, or the same measure taken in another pass
  // over the particles): only a state beyond the bound is searched, for the particle to name.
  // Returns the largest |v - u_inf(x)| dt / d (the adaptive time step's measure of the motion).
  double check_measured_particles(const ParticleSystem& particles, const SimpleShearFlow& flow, double dt,
                                  double largest_fraction) const;
  void check_overlap(std::uint64_t id_i, std::uint64_t id_j, double overlap, double smaller_diameter) const;
  // Stops the run with `what` (also a term's own check, e.g. a solve that did not converge),
  // naming the step, strain and time.
  [[noreturn]] void fail(const std::string& what) const;

 private:
  BlowUpBounds bounds_;
  Clock clock_;
};

}  // namespace thicket::physics
