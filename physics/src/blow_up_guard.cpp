#include "thicket/physics/blow_up_guard.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "thicket/framework/simulation_error.hpp"
#include "thicket/physics/pair_force_buffers.hpp"  // min_particles_per_parallel_loop

namespace thicket::physics {

void BlowUpGuard::fail(const std::string& what) const {
  std::ostringstream message;
  message << "step " << clock_.step << " (strain " << clock_.strain << ", time " << clock_.time << "): " << what;
  throw SimulationError(message.str());
}

double largest_step_fraction(const ParticleSystem& particles, const SimpleShearFlow& flow, double dt, int threads) {
  // No branch per particle: a NaN or infinite value turns `poison` into a NaN (0 * inf is NaN).
  const double gdot = flow.shear_rate;
  const double dt_sq = dt * dt;
  double largest_fraction_sq = 0.0;
  double poison = 0.0;
  const std::size_t n = particles.size();
#pragma omp parallel for num_threads(threads) schedule(static) reduction(max : largest_fraction_sq) \
    reduction(+ : poison) if (n >= min_particles_per_parallel_loop)
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& x = particles.position[k];
    const Vec3& v = particles.velocity[k];
    const Vec3& w = particles.angular_velocity[k];
    const double cx = v.x() - gdot * x.y();
    const double step_sq = (cx * cx + v.y() * v.y() + v.z() * v.z()) * dt_sq;
    const double d = 2.0 * particles.radius[k];
    poison += (x.x() + x.y() + x.z() + v.x() + v.y() + v.z() + w.x() + w.y() + w.z()) * 0.0;
    largest_fraction_sq = std::max(largest_fraction_sq, step_sq / (d * d));
  }
  return std::sqrt(largest_fraction_sq) + poison;
}

double BlowUpGuard::check_particles(const ParticleSystem& particles, const SimpleShearFlow& flow, double dt,
                                    int threads) const {
  // The cheap pass first; only a state beyond the bound (or not finite) is searched again
  // below for the particle to name.
  const double largest = largest_step_fraction(particles, flow, dt, threads);
  if (largest <= bounds_.max_step_fraction) return largest;
  const double max_fraction_sq = bounds_.max_step_fraction * bounds_.max_step_fraction;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const Vec3& x = particles.position[k];
    const Vec3& v = particles.velocity[k];
    if (!x.allFinite() || !v.allFinite() || !particles.angular_velocity[k].allFinite()) {
      std::ostringstream what;
      what << "particle " << particles.id[k] << " has a non-finite position or velocity (position ["
           << x.transpose() << "], velocity [" << v.transpose()
           << "]); lower integrator.timestep (or use auto) or raise forces.contact.stiffness";
      fail(what.str());
    }
    const double d = 2.0 * particles.radius[k];
    const double step_sq = ((v - flow.velocity_at(x)) * dt).squaredNorm();
    if (step_sq > max_fraction_sq * d * d) {
      std::ostringstream what;
      what << "particle " << particles.id[k] << " moved " << std::sqrt(step_sq)
           << " relative to the imposed flow in one step, more than " << bounds_.max_step_fraction
           << " of its diameter " << d << "; lower integrator.timestep (or use auto)";
      fail(what.str());
    }
  }
  // The cheap pass and the exact one disagree only by round-off at the bound.
  return largest;
}

void BlowUpGuard::check_overlap(std::uint64_t id_i, std::uint64_t id_j, double overlap,
                                double smaller_diameter) const {
  if (overlap <= bounds_.max_overlap_fraction * smaller_diameter) return;
  std::ostringstream what;
  what << "particles " << id_i << " and " << id_j << " overlap by " << overlap << " ("
       << 100.0 * overlap / smaller_diameter << "% of the smaller diameter " << smaller_diameter
       << ", bound " << 100.0 * bounds_.max_overlap_fraction
       << "%); raise forces.contact.stiffness or lower integrator.timestep";
  fail(what.str());
}

}  // namespace thicket::physics
