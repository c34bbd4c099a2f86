#pragma once
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "thicket/physics/force_term.hpp"

namespace thicket::physics {

struct ContactParameters {
  double stiffness = 1e4;  // k_n, force per overlap
  double damping = 0.0;    // gamma_n of the normal dashpot, force per normal relative speed
};

// One touching pair (gap h < 0) as of the last force evaluation.
struct Contact {
  std::uint32_t i = 0;  // i < j
  std::uint32_t j = 0;
  MinimumImage separation;           // r_ij = x_j - x_i and its image
  double overlap = 0.0;              // delta = -h > 0
  double normal_force = 0.0;         // -(F^C_i . n): positive when repulsive
  Vec3 tangential_force = Vec3::Zero();  // F^C_t on i (zero: frictionless at this milestone)
  // The tangential spring stretch s of Silbert et al. (2001). Kept per contact so that the
  // next milestone's friction can carry it from step to step (matched by particle ids).
  Vec3 tangential_stretch = Vec3::Zero();
  ContactState state = ContactState::frictionless;
};

// Hookean normal contact with an optional normal dashpot (docs/physics.md, "Contacts"):
//   F^C_i = -(k_n delta + gamma_n (v_ij . n)) n,  F^C_j = -F^C_i,
// n = r_ij/|r_ij|, v_ij = v_i - v_j with the Lees-Edwards velocity of j's image.
// Frictionless at this milestone: no tangential force, no torque.
class ContactForce final : public ForceTerm {
 public:
  explicit ContactForce(const ContactParameters& parameters);

  [[nodiscard]] std::string_view name() const override { return "contact"; }
  [[nodiscard]] std::optional<double> pair_reach() const override { return 0.0; }
  void add_forces(const ForceContext& context, ParticleSystem& particles) override;
  // sigma^C = (1/V) sum_contacts sym(r_ij (x) F^C_i): see docs/physics.md of the project for
  // why this is physics.md's -(1/V) sum r_ij (x) F_ij with F_ij the force i exerts on j.
  void add_stress(const ForceContext& context, const ParticleSystem& particles,
                  StressParts& stress) const override;
  void describe_contacts(std::vector<ContactRecord>& contacts) const override;
  void check_bounds(const BlowUpGuard& guard, const ParticleSystem& particles) const override;

  [[nodiscard]] const ContactParameters& parameters() const { return parameters_; }
  [[nodiscard]] const std::vector<Contact>& contacts() const { return contacts_; }

 private:
  ContactParameters parameters_;
  std::vector<Contact> contacts_;
  // The contact with the largest overlap relative to its smaller diameter, for the guard.
  std::optional<std::size_t> deepest_;
};

}  // namespace thicket::physics
