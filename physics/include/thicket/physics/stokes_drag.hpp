#pragma once
#include <optional>
#include <string_view>

#include "thicket/physics/force_term.hpp"

namespace thicket::physics {

// Stokes drag relative to the imposed flow (docs/physics.md, "Stokes drag"):
//   F^S_i = -3 pi eta_f d_i (v_i - u_inf(x_i)),  T^S_i = -pi eta_f d_i^3 (omega_i - omega_inf).
// It also carries the hydrodynamic stress of the dilute suspension: the isolated-particle
// stresslet (1/V) sum_i (20/3) pi eta_f a_i^3 E_inf = 5 phi eta_f E_inf (Einstein's
// eta_s = 1 + 2.5 phi) and the solvent's 2 eta_f E_inf. A scene without drag has no fluid stress.
class StokesDrag final : public ForceTerm {
 public:
  explicit StokesDrag(double viscosity);

  [[nodiscard]] std::string_view name() const override { return "drag"; }
  [[nodiscard]] std::optional<double> pair_reach() const override { return std::nullopt; }
  void add_forces(const ForceContext& context, ParticleSystem& particles) override;
  void add_stress(const ForceContext& context, const ParticleSystem& particles,
                  StressParts& stress) const override;

  [[nodiscard]] double viscosity() const { return viscosity_; }

 private:
  double viscosity_;
};

}  // namespace thicket::physics
