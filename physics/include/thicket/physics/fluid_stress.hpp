#pragma once
#include "thicket/framework/snapshot.hpp"
#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/particle_system.hpp"

namespace thicket::physics {

// The stress of the suspending fluid that no pair term carries (spec, "Stress and viscosity"):
//   stresslet += (1/V) sum_i (20/3) pi eta_f a_i^3 E_inf = 5 phi eta_f E_inf (Einstein's
//                eta_s = 1 + 2.5 phi: the isolated-particle stresslet),
//   solvent   += 2 eta_f E_inf.
// Added once per snapshot when the scene models a fluid (a term with a suspending_fluid_viscosity:
// drag or lubrication); a dry scene has no fluid stress.
void add_fluid_stress(const ParticleSystem& particles, const LeesEdwardsBox& box, double viscosity,
                      StressParts& stress);

}  // namespace thicket::physics
