#include "thicket/framework/snapshot.hpp"

#include <utility>

namespace thicket {
namespace {

// What the message calls the data of a need, and the enumerator's name.
struct NeedNames {
  const char* data;
  const char* enumerator;
};

NeedNames names_of(Need need) {
  switch (need) {
    case Need::positions: return {"positions were", "positions"};
    case Need::velocities: return {"velocities (translational and angular) were", "velocities"};
    case Need::contacts: return {"contacts were", "contacts"};
    case Need::stress: return {"the stress was", "stress"};
    case Need::near_contacts: return {"near contacts were", "near_contacts"};
  }
  return {"data were", "?"};
}

}  // namespace

void SnapshotView::missing(Need need) {
  const NeedNames names = names_of(need);
  throw UnrequestedSnapshotData(need, std::string("snapshot: ") + names.data +
                                          " not requested (the observer's needs() lacks Need::" + names.enumerator +
                                          ")");
}

const ModelView& SnapshotView::model() const {
  if (model_ == nullptr) {
    throw std::logic_error(
        "snapshot: it carries no model description (a view made by hand or read from a file; set_model gives it one)");
  }
  return *model_;
}

void SnapshotView::check_per_particle(std::size_t size, const char* what) const {
  if (size != ids_.size()) {
    throw std::invalid_argument("SnapshotView: " + std::to_string(size) + " " + what + " for " +
                                std::to_string(ids_.size()) + " particles (set_particles first)");
  }
}

void SnapshotView::set_particles(std::span<const std::uint64_t> ids, std::span<const double> radii,
                                 std::span<const std::uint8_t> species) {
  for (const auto& [size, what] : {std::pair{radii.size(), "radii"}, std::pair{species.size(), "species"}}) {
    if (size != ids.size()) {
      throw std::invalid_argument("SnapshotView::set_particles: " + std::to_string(size) + " " + what + " for " +
                                  std::to_string(ids.size()) + " ids");
    }
  }
  ids_ = ids;
  radii_ = radii;
  species_ = species;
}

void SnapshotView::set_positions(std::span<const Vec3> positions) {
  check_per_particle(positions.size(), "positions");
  positions_ = positions;
  provided_ |= Need::positions;
}

void SnapshotView::set_velocities(std::span<const Vec3> velocities, std::span<const Vec3> angular_velocities) {
  check_per_particle(velocities.size(), "velocities");
  check_per_particle(angular_velocities.size(), "angular velocities");
  velocities_ = velocities;
  angular_velocities_ = angular_velocities;
  provided_ |= Need::velocities;
}

void SnapshotView::set_contacts(std::span<const ContactRecord> contacts) {
  contacts_ = contacts;
  provided_ |= Need::contacts;
}

void SnapshotView::set_near_contacts(std::span<const ContactRecord> near_contacts) {
  near_contacts_ = near_contacts;
  provided_ |= Need::near_contacts;
}

void SnapshotView::set_stress(const StressParts& stress) {
  stress_ = &stress;
  provided_ |= Need::stress;
}

SnapshotView SnapshotView::restricted_to(Needs needs) const {
  SnapshotView view = *this;
  view.provided_ = provided_ & needs;
  if (!view.has(Need::positions)) view.positions_ = {};
  if (!view.has(Need::velocities)) {
    view.velocities_ = {};
    view.angular_velocities_ = {};
  }
  if (!view.has(Need::contacts)) view.contacts_ = {};
  if (!view.has(Need::near_contacts)) view.near_contacts_ = {};
  if (!view.has(Need::stress)) view.stress_ = nullptr;
  return view;
}

}  // namespace thicket
