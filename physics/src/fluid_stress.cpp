#include "thicket/physics/fluid_stress.hpp"

#include <numbers>

namespace thicket::physics {

void add_fluid_stress(const ParticleSystem& particles, const LeesEdwardsBox& box, double viscosity,
                      StressParts& stress) {
  const Mat3 e_inf = box.flow().strain_rate();
  double cubed_radii = 0.0;
  for (const double a : particles.radius) cubed_radii += a * a * a;
  stress.stresslet += (20.0 / 3.0) * std::numbers::pi * viscosity * cubed_radii / box.volume() * e_inf;
  stress.solvent += 2.0 * viscosity * e_inf;
}

}  // namespace thicket::physics
