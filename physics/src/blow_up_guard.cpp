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
  const double gdot = flow.shear_rate;
  const double dt_sq = dt * dt;
  double largest_fraction_sq = 0.0;
  // A NaN measure is lost by the maximum and kept by the sum (0 * NaN is NaN).
  double poison = 0.0;
  const std::size_t n = particles.size();
#pragma omp parallel for num_threads(threads) schedule(static) reduction(max : largest_fraction_sq) \
    reduction(+ : poison) if (n >= min_particles_per_parallel_loop)
  for (std::size_t k = 0; k < n; ++k) {
    const double measure = step_fraction_sq_or_nan(particles.position[k], particles.velocity[k],
                                                   particles.angular_velocity[k], particles.radius[k], gdot, dt_sq);
    largest_fraction_sq = std::max(largest_fraction_sq, measure);
    poison += measure * 0.0;
  }
  return std::sqrt(largest_fraction_sq + poison);
}

double BlowUpGuard::check_measured_particles(const ParticleSystem& particles, const SimpleShearFlow& flow, double dt,
                                             double largest) const {
  // The cheap pass first; only a state beyond the bound (or not finite) is searched again
  // below for the particle to name.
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
