#pragma once
#include <optional>
#include <string_view>

#include "thicket/physics/force_term.hpp"

namespace thicket::physics {

// Stokes drag relative to the imposed flow (docs/physics.md, "Stokes drag"):
//   F^S_i = -3 pi eta_f d_i (v_i - u_inf(x_i)),  T^S_i = -pi eta_f d_i^3 (omega_i - omega_inf).
// A one-body term: it adds no stress of its own. Being hydrodynamic, it makes the module add the
// fluid's stress (isolated-particle stresslet and solvent, fluid_stress.hpp).
class StokesDrag final : public ForceTerm {
 public:
  explicit StokesDrag(double viscosity);

  [[nodiscard]] std::string_view name() const override { return "drag"; }
  [[nodiscard]] std::optional<double> pair_reach() const override { return std::nullopt; }
  void add_forces(const ForceContext& context, ParticleSystem& particles) override;
  // No memory between steps (the pairs of an evaluation are found anew at the next).
  [[nodiscard]] bool resumable() const override { return true; }
  void add_stress(const ForceContext& context, const ParticleSystem& particles,
                  StressParts& stress) const override;
  [[nodiscard]] std::optional<double> suspending_fluid_viscosity() const override { return viscosity_; }
  void describe_timescales(TimescaleInputs& inputs) const override { inputs.drag_viscosity = viscosity_; }

  [[nodiscard]] double viscosity() const { return viscosity_; }

 private:
  double viscosity_;
};

}  // namespace thicket::physics
