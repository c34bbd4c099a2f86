#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "thicket/framework/clock.hpp"
#include "thicket/framework/linear_algebra.hpp"
#include "thicket/framework/model_view.hpp"
#include "thicket/framework/needs.hpp"

namespace thicket {

// Contact states as the paper counts them: no friction active (CLM below threshold or mu = 0),
// friction active and below the Coulomb cap, friction at the Coulomb cap (mobilized).
enum class ContactState : std::uint8_t { frictionless = 0, sticking = 1, sliding = 2 };

// One contact (gap h < 0) between particles i < j, as seen by observers. A near contact (in
// SnapshotView::near_contacts()) is the same record for a pair at 0 <= h < h_min: overlap = -h <= 0,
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

// A SnapshotView was asked for data it does not hold: the observer's needs() lack it (the
// physics fills only what was asked for), or a view made by hand was not given it. It names
// the missing need; a programming error in the observer, not a property of the run.
class UnrequestedSnapshotData : public std::logic_error {
 public:
  UnrequestedSnapshotData(Need need, const std::string& message) : std::logic_error(message), need_(need) {}
  [[nodiscard]] Need need() const { return need_; }

 private:
  Need need_;
};

// A read-only view of the physics state at one event, valid only during the observer
// callbacks of that event. The particles (ids, radii, species), the clock, the box and the step
// are always there; each other array only when its Need was asked for (provided()), and asking
// for one that was not throws UnrequestedSnapshotData naming the need. The physics module (or
// a test, by hand) fills a view with the set_ functions, each of which marks its need provided.
class SnapshotView {
 public:
  Clock clock;
  BoxView box;
  double timestep = 0.0;

  // Every particle, in the order the contacts' i, j index; the same length each.
  [[nodiscard]] std::size_t particle_count() const { return ids_.size(); }
  [[nodiscard]] std::span<const std::uint64_t> ids() const { return ids_; }
  [[nodiscard]] std::span<const double> radii() const { return radii_; }
  [[nodiscard]] std::span<const std::uint8_t> species() const { return species_; }  // 0 = smallest diameter, 1 = next, ...

  // What this view holds beyond the particles.
  [[nodiscard]] Needs provided() const { return provided_; }
  [[nodiscard]] bool has(Need need) const { return provided_.has(need); }

  [[nodiscard]] std::span<const Vec3> positions() const { return require(Need::positions, positions_); }
  [[nodiscard]] std::span<const Vec3> velocities() const { return require(Need::velocities, velocities_); }
  [[nodiscard]] std::span<const Vec3> angular_velocities() const {
    return require(Need::velocities, angular_velocities_);
  }
  [[nodiscard]] std::span<const ContactRecord> contacts() const { return require(Need::contacts, contacts_); }
  // Pairs not touching inside the lubrication's regularised gap, 0 <= h < h_min (empty without
  // lubrication), with their normal lubrication force.
  [[nodiscard]] std::span<const ContactRecord> near_contacts() const {
    return require(Need::near_contacts, near_contacts_);
  }
  [[nodiscard]] const StressParts& stress() const { return *require(Need::stress, stress_); }
  // The model the state belongs to (the physics module's; a view made by hand or read from a
  // file has none unless given one, and then this throws std::logic_error).
  [[nodiscard]] const ModelView& model() const;
  [[nodiscard]] bool has_model() const { return model_ != nullptr; }

  // Filling the view. The arrays are not copied: they must outlive the view's use. The
  // per-particle arrays must have one entry per particle (set_particles first); a mismatch
  // throws std::invalid_argument.
  void set_particles(std::span<const std::uint64_t> ids, std::span<const double> radii,
                     std::span<const std::uint8_t> species);
  void set_positions(std::span<const Vec3> positions);
  void set_velocities(std::span<const Vec3> velocities, std::span<const Vec3> angular_velocities);
  void set_contacts(std::span<const ContactRecord> contacts);
  void set_near_contacts(std::span<const ContactRecord> near_contacts);
  void set_stress(const StressParts& stress);
  void set_model(const ModelView& model) { model_ = &model; }

  // The same view holding only what `needs` asks for of what it holds: what the scheduler hands
  // each due observer, so that an observer that forgets a need fails however many others ask.
  [[nodiscard]] SnapshotView restricted_to(Needs needs) const;

 private:
  template <typename T>
  [[nodiscard]] const T& require(Need need, const T& data) const {
    if (!provided_.has(need)) missing(need);
    return data;
  }
  [[noreturn]] static void missing(Need need);
  void check_per_particle(std::size_t size, const char* what) const;

  Needs provided_;
  std::span<const std::uint64_t> ids_;
  std::span<const double> radii_;
  std::span<const std::uint8_t> species_;
  std::span<const Vec3> positions_;
  std::span<const Vec3> velocities_;
  std::span<const Vec3> angular_velocities_;
  std::span<const ContactRecord> contacts_;
  std::span<const ContactRecord> near_contacts_;
  const StressParts* stress_ = nullptr;
  const ModelView* model_ = nullptr;
};

}  // namespace thicket
