#include "thicket/physics/overlap_relaxation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "thicket/physics/neighbour_list.hpp"

namespace thicket::physics {
namespace {

// FIRE's constants as the paper recommends them.
constexpr int delay_steps = 5;           // N_min
constexpr double step_increase = 1.1;    // f_inc
constexpr double step_decrease = 0.5;    // f_dec
constexpr double mixing_start = 0.1;     // alpha_start
constexpr double mixing_decay = 0.99;    // f_alpha

// Harmonic overlap forces; returns the largest overlap relative to the smaller diameter.
double overlap_forces(std::span<const Vec3> positions, std::span<const double> radii, const LeesEdwardsBox& box,
                      std::span<const NeighbourPair> pairs, std::vector<Vec3>& forces) {
  std::fill(forces.begin(), forces.end(), Vec3::Zero());
  double worst = 0.0;
  for (const NeighbourPair& pair : pairs) {
    const Vec3 r = box.minimum_image(positions[pair.i], positions[pair.j]).branch;
    const double touching = radii[pair.i] + radii[pair.j];
    const double distance_sq = r.squaredNorm();
    if (distance_sq >= touching * touching) continue;
    const double distance = std::sqrt(distance_sq);
    const double overlap = touching - distance;
    // Coincident centres have no direction: push apart along x.
    const Vec3 n = distance > 0.0 ? Vec3(r / distance) : Vec3::UnitX();
    forces[pair.i] -= overlap * n;
    forces[pair.j] += overlap * n;
    worst = std::max(worst, overlap / (2.0 * std::min(radii[pair.i], radii[pair.j])));
  }
  return worst;
}

}  // namespace

RelaxationResult OverlapRelaxation::relax(std::span<Vec3> positions, std::span<const double> radii,
                                          const LeesEdwardsBox& box) const {
  const std::size_t n = positions.size();
  const double smallest = radii.empty() ? 1.0 : *std::min_element(radii.begin(), radii.end());
  NeighbourList list(0.0, 0.4 * smallest);
  list.build({positions.data(), n}, radii, box);
  std::vector<Vec3> velocities(n, Vec3::Zero());
  std::vector<Vec3> forces(n, Vec3::Zero());

  RelaxationResult result;
  double step = settings_.initial_step;
  double mixing = mixing_start;
  int since_negative = 0;
  result.max_overlap_fraction = overlap_forces({positions.data(), n}, radii, box, list.pairs(), forces);
  while (result.max_overlap_fraction > settings_.tolerance && result.iterations < settings_.max_iterations) {
    ++result.iterations;
    // Semi-implicit Euler with FIRE's velocity mixing.
    double power = 0.0;
    double v_norm_sq = 0.0;
    double f_norm_sq = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      velocities[k] += step * forces[k];
      power += forces[k].dot(velocities[k]);
      v_norm_sq += velocities[k].squaredNorm();
      f_norm_sq += forces[k].squaredNorm();
    }
    if (power > 0.0) {
      const double scale = f_norm_sq > 0.0 ? mixing * std::sqrt(v_norm_sq / f_norm_sq) : 0.0;
      for (std::size_t k = 0; k < n; ++k) velocities[k] = (1.0 - mixing) * velocities[k] + scale * forces[k];
      if (++since_negative > delay_steps) {
        step = std::min(step * step_increase, settings_.max_step);
        mixing *= mixing_decay;
      }
    } else {
      std::fill(velocities.begin(), velocities.end(), Vec3::Zero());
      step *= step_decrease;
      mixing = mixing_start;
      since_negative = 0;
    }
    // FIRE moves the particles with no imposed flow: all of the motion counts.
    list.add_displacements(positions, velocities, 0.0, step);
    Vec3 unused = Vec3::Zero();
    for (std::size_t k = 0; k < n; ++k) {
      positions[k] += step * velocities[k];
      box.wrap(positions[k], unused);
    }
    if (list.needs_rebuild(box)) list.build({positions.data(), n}, radii, box);
    result.max_overlap_fraction = overlap_forces({positions.data(), n}, radii, box, list.pairs(), forces);
  }
  result.converged = result.max_overlap_fraction <= settings_.tolerance;
  return result;
}

}  // namespace thicket::physics
