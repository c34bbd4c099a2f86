// An example force-term plugin: the screened electrostatic repulsion between the particles of a
// charge-stabilised suspension, which together with the critical load model gives the
// shear-thickening rheology of Mari, Seto, Morris & Denn, J. Rheol. 58, 1693 (2014):
//   F_i = -F_R exp(-h/lambda) n   for 0 <= h < cutoff * lambda,
//   F_i = -F_R n                  for h < 0 (touching: the force at contact, as Mari et al.),
// with h = |r_ij| - a_i - a_j the surface gap, n = r_ij/|r_ij| from i to j, F_j = -F_i.
// Built out of tree against an installed thicket (docs/writing-a-force.md):
//   cmake --install build/release --prefix ~/.local/thicket
//   cmake -S physics/examples -B build/force-example -DCMAKE_PREFIX_PATH=$HOME/.local/thicket
//   cmake --build build/force-example
// and named under `plugins:` in a scene, which then says `forces: {repulsion: {...}}`.
#include <cmath>
#include <memory>
#include <numbers>
#include <string_view>

#include "thicket/framework/parameter_binding.hpp"
#include "thicket/framework/plugin.hpp"
#include "thicket/physics/central_pair_force.hpp"
#include "thicket/physics/force_term_registry.hpp"

namespace example {

// The term's parameters: the member initialisers are the defaults the scene gets.
struct RepulsionParameters {
  double force = 1.0;              // F_R, the force at contact (force units of the scene)
  double screening_length = 0.05;  // lambda, the Debye length (length units of the scene, d_s)
  double cutoff = 7.0;             // in screening lengths: no force beyond h = cutoff * lambda
};

// Each key once: its name, doc and bounds; the defaults come from the struct.
thicket::ParameterBinding<RepulsionParameters> repulsion_binding() {
  thicket::ParameterBinding<RepulsionParameters> binding(
      "repulsion", "screened electrostatic repulsion F_R exp(-h/lambda) along the line of centres");
  binding.real(&RepulsionParameters::force, "force", "F_R, the repulsion at contact (force units)").greater_than(0.0);
  binding.real(&RepulsionParameters::screening_length, "screening_length",
               "lambda, the screening (Debye) length over which the repulsion decays (length units)")
      .greater_than(0.0);
  binding.real(&RepulsionParameters::cutoff, "cutoff",
               "the force is cut to zero beyond h = cutoff * lambda (7: F_R e^-7 = 1e-3 F_R, as LF_DEM)")
      .greater_than(0.0);
  return binding;
}

class ElectrostaticRepulsion final : public thicket::physics::CentralPairForce {
 public:
  explicit ElectrostaticRepulsion(const RepulsionParameters& parameters)
      : CentralPairForce(parameters.cutoff * parameters.screening_length), parameters_(parameters) {}

  [[nodiscard]] std::string_view name() const override { return "repulsion"; }

  [[nodiscard]] double magnitude(double gap, double, double) const override {
    return gap < 0.0 ? parameters_.force : parameters_.force * std::exp(-gap / parameters_.screening_length);
  }

  // The repulsion is a spring of stiffness F_R/lambda at contact: two of the smallest spheres
  // oscillate on it in pi sqrt(m_eff lambda/F_R), which the step must resolve like a contact
  // time (auto t/50, limit t/10).
  void describe_timescales(thicket::physics::TimescaleInputs& inputs) const override {
    const double reduced_mass = 0.5 * inputs.smallest_mass;
    inputs.term_scales.push_back(
        {"repulsion_time", "repulsion time pi sqrt(m_eff lambda/F_R)",
         std::numbers::pi * std::sqrt(reduced_mass * parameters_.screening_length / parameters_.force), 1.0 / 50.0,
         1.0 / 10.0});
  }

 private:
  RepulsionParameters parameters_;
};

void register_components(thicket::Registry& registry) {
  const thicket::ParameterBinding<RepulsionParameters> binding = repulsion_binding();
  thicket::physics::add_force_term(
      registry,
      {"repulsion",
       "screened electrostatic repulsion F_R exp(-h/lambda) for gaps h >= 0, F_R in contact (Mari et al. 2014)",
       binding.schema()},
      [binding](const thicket::Settings& parameters, thicket::physics::ForceTermSetup&) {
        return std::make_unique<ElectrostaticRepulsion>(binding.read(parameters));
      });
}

}  // namespace example

// Exports the entry points thicket looks for when it loads the plugin.
THICKET_PLUGIN(example::register_components)
