#pragma once
#include <cstdint>
#include <string_view>

namespace thicket {

// Which Coulomb bound a frictional contact obeys under the critical load model.
enum class FrictionCap : std::uint8_t {
  full,     // |F_t| <= mu |F_n| (the paper)
  reduced,  // |F_t| <= mu (|F_n| - F_CLM) (LF_DEM's choice)
};

// The scene's spelling of a cap (forces.contact.cap): "full" or "reduced".
[[nodiscard]] constexpr std::string_view friction_cap_name(FrictionCap cap) {
  return cap == FrictionCap::reduced ? "reduced" : "full";
}

// The Coulomb law of a frictional contact with the critical load model (docs/physics.md,
// "Contacts"), as a function of the contact's load |F_n| (the normal contact force with its
// dashpot). The contact term bounds its tangential force with it, and observers measure against
// the same law (the physics hands it to them, ModelView::friction): it is written only here.
struct FrictionLaw {
  double friction = 0.0;       // mu; 0: frictionless
  double critical_load = 0.0;  // F_CLM: friction acts only while |F_n| > F_CLM
  FrictionCap cap = FrictionCap::full;

  [[nodiscard]] bool frictional() const { return friction > 0.0; }
  // Friction acts on a contact of this load: mu > 0 and |F_n| > F_CLM (strictly; a NaN load has
  // none).
  [[nodiscard]] bool active(double load) const { return friction > 0.0 && load > critical_load; }
  // The largest |F_t| a contact of this load with friction active takes before it slides:
  // mu |F_n|, or mu (|F_n| - F_CLM) with the reduced cap.
  [[nodiscard]] double bound(double load) const {
    return friction * (cap == FrictionCap::reduced ? load - critical_load : load);
  }
};

}  // namespace thicket
