#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "thicket/framework/clock.hpp"
#include "thicket/framework/linear_algebra.hpp"
#include "thicket/framework/needs.hpp"

namespace thicket {

// Contact states as the paper counts them: no friction active (CLM below threshold or mu = 0),
// friction active and below the Coulomb cap, friction at the Coulomb cap (mobilized).
enum class ContactState : std::uint8_t { frictionless = 0, sticking = 1, sliding = 2 };

// One contact (gap h < 0) between particles i < j, as seen by observers. A near contact (in
// SnapshotView::near_contacts) is the same record for a pair at 0 <= h < h_min: overlap = -h <= 0,
// normal_contact = 0, tangential = 0, state frictionless.
struct ContactRecord {
  std::uint32_t i = 0;             // indices into the snapshot's particle arrays
  std::uint32_t j = 0;
  Vec3 branch = Vec3::Zero();      // r_ij = x_j - x_i through the Lees-Edwards minimum image
  // Which periodic image of j the branch vector points to: x_j + sum_k image[k] L_k (plus the
  // Lees-Edwards x shift image[1] * Delta) - x_i = branch. Needed to detect wrapping cycles.
  std::array<std::int32_t, 3> image{0, 0, 0};
  double overlap = 0.0;            // delta = -h > 0
  double normal_contact = 0.0;     // |F^C_n|, positive when repulsive
  double normal_lubrication = 0.0; // lubrication force along -n on i, positive when repulsive
  Vec3 tangential = Vec3::Zero();  // F^C_t acting on i
  ContactState state = ContactState::frictionless;

  [[nodiscard]] double normal_total() const { return normal_contact + normal_lubrication; }
};

// The stress tensor (units eta_f * gdot when divided by the viscosity and rate) split into parts.
struct StressParts {
  Mat3 contact = Mat3::Zero();
  Mat3 lubrication = Mat3::Zero();
  Mat3 stresslet = Mat3::Zero();
  Mat3 solvent = Mat3::Zero();
  Mat3 kinetic = Mat3::Zero();
  // The parts of the other force terms (plugins), each under its term's name, in the order
  // the terms are summed (empty without such terms).
  std::vector<std::pair<std::string, Mat3>> other_terms;

  // The part of the other term `name`, added (zero) if it is not there yet.
  [[nodiscard]] Mat3& other_term(std::string_view name) {
    for (auto& [term, part] : other_terms) {
      if (term == name) return part;
    }
    return other_terms.emplace_back(std::string(name), Mat3::Zero()).second;
  }
  [[nodiscard]] Mat3 total() const {
    Mat3 sum = contact + lubrication + stresslet + solvent + kinetic;
    for (const auto& [term, part] : other_terms) sum += part;
    return sum;
  }
};

// The periodic Lees-Edwards box: flow x, gradient y, vorticity z.
struct BoxView {
  Vec3 size = Vec3::Ones();
  double shear_offset = 0.0;  // Delta(t) = gdot L_y t mod L_x
  double shear_rate = 0.0;
  [[nodiscard]] double volume() const { return size.x() * size.y() * size.z(); }
};

// A read-only view of the physics state at one event. It is valid only during the observer
// callbacks of that event; arrays not covered by `provided` are empty.
struct SnapshotView {
  Clock clock;
  Needs provided;
  BoxView box;
  double timestep = 0.0;
  double fluid_viscosity = 1.0;
  std::span<const std::uint64_t> ids;
  std::span<const double> radii;
  std::span<const std::uint8_t> species;  // 0 = smallest diameter, 1 = next, ...
  std::span<const Vec3> positions;
  std::span<const Vec3> velocities;
  std::span<const Vec3> angular_velocities;
  std::span<const ContactRecord> contacts;
  // Pairs not touching inside the lubrication's regularised gap, 0 <= h < h_min (empty without
  // lubrication), with their normal lubrication force (Need::near_contacts).
  std::span<const ContactRecord> near_contacts;
  const StressParts* stress = nullptr;

  [[nodiscard]] std::size_t particle_count() const { return ids.size(); }
};

}  // namespace thicket
