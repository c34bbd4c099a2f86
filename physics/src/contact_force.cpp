#include "thicket/physics/contact_force.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

#include "pair_ranges.hpp"

namespace thicket::physics {

ContactForce::ContactForce(const ContactParameters& parameters)
    : parameters_(parameters), tangential_stiffness_(parameters.tangential_ratio * parameters.stiffness) {
  if (!(parameters.stiffness > 0.0) || !(parameters.damping >= 0.0)) {
    throw std::invalid_argument("ContactForce: stiffness must be > 0 and damping >= 0");
  }
  if (!(parameters.tangential_ratio > 0.0) || !std::isfinite(parameters.tangential_ratio) ||
      !(parameters.friction >= 0.0) || !std::isfinite(parameters.friction) || !(parameters.critical_load >= 0.0) ||
      !std::isfinite(parameters.critical_load)) {
    throw std::invalid_argument(
        "ContactForce: tangential_ratio must be > 0, friction and critical_load >= 0, all finite");
  }
}

void ContactForce::restore_springs(std::span<const TangentialSpring> springs) {
  // A frictionless term keeps no history (and pays nothing for it).
  if (!frictional()) return;
  detached_.restore(springs);
  springs_detached_ = true;
}

void ContactForce::release_pairs(const ForceContext& context, const ParticleSystem& particles) {
  if (!frictional() || springs_detached_) return;
  detached_.begin();
  for (std::size_t p = 0; p < context.pairs.size() && p < stretch_.size(); ++p) {
    if (!spring_held_[p]) continue;
    const NeighbourPair& pair = context.pairs[p];
    detached_.keep(particles.id[pair.i], particles.id[pair.j], stretch_[p]);
  }
  detached_.end();
  springs_detached_ = true;
}

void ContactForce::attach_springs(const ForceContext& context, const ParticleSystem& particles) {
  const std::size_t count = context.pairs.size();
  const bool same_pairs = slot_generation_ == context.pair_generation && stretch_.size() == count &&
                          slot_pairs_.data() == context.pairs.data();
  if (same_pairs && !springs_detached_) return;
  if (!springs_detached_ && slot_generation_ >= 0) {
    throw std::logic_error("ContactForce: the pair list changed without release_pairs (its springs would be lost)");
  }
  stretch_.assign(count, Vec3::Zero());
  spring_held_.assign(count, 0);
  if (!detached_.springs().empty()) {
    // Pairs ascend in (i, j), and so in ids whenever ids ascend with the index: the history's
    // cursor then finds each spring in O(1).
    for (std::size_t p = 0; p < count; ++p) {
      const NeighbourPair& pair = context.pairs[p];
      const Vec3 stretch = detached_.find(particles.id[pair.i], particles.id[pair.j]);
      if (stretch != Vec3::Zero()) {
        stretch_[p] = stretch;
        spring_held_[p] = 1;
      }
    }
  }
  detached_.begin();
  detached_.end();
  springs_detached_ = false;
  slot_pairs_ = context.pairs;
  slot_generation_ = context.pair_generation;
}

void ContactForce::add_forces(const ForceContext& context, ParticleSystem& particles) {
  if (frictional()) attach_springs(context, particles);
  const std::size_t threads = context.buffers ? static_cast<std::size_t>(context.buffers->threads()) : 1;
  contacts_.resize(threads);
  deepest_.assign(threads, std::nullopt);
  for (auto& list : contacts_) list.clear();
  for_pair_ranges(context, particles, [&](int thread, std::size_t begin, std::size_t end, Vec3* force, Vec3* torque) {
    add_range(context, particles, begin, end, force, torque, contacts_[static_cast<std::size_t>(thread)]);
  });
  for (std::size_t t = 0; t < threads; ++t) {
    double deepest_fraction = 0.0;
    for (std::size_t c = 0; c < contacts_[t].size(); ++c) {
      const Contact& contact = contacts_[t][c];
      const double fraction = contact.overlap / (2.0 * std::min(particles.radius[contact.i], particles.radius[contact.j]));
      if (fraction > deepest_fraction) {
        deepest_fraction = fraction;
        deepest_[t] = c;
      }
    }
  }
}

void ContactForce::add_range(const ForceContext& context, const ParticleSystem& particles, std::size_t begin,
                             std::size_t end, Vec3* force, Vec3* torque, std::vector<Contact>& contacts) {
  // The frictionless fast path: no history is looked up, kept or updated.
  const bool with_friction = frictional();
  const PairFrame frame = context.pair_frame();
  const Vec3* position = particles.position.data();
  const Vec3* velocity = particles.velocity.data();
  const double* radius = particles.radius.data();
  for (std::size_t p = begin; p < end; ++p) {
    const NeighbourPair& pair = context.pairs[p];
    const Vec3 branch = position[pair.j] - position[pair.i] + frame.shift(pair.image);
    const double distance_sq = branch.squaredNorm();
    const double touching = radius[pair.i] + radius[pair.j];
    if (distance_sq >= touching * touching) {
      if (with_friction && spring_held_[p]) {
        spring_held_[p] = 0;
        stretch_[p] = Vec3::Zero();
      }
      continue;
    }

    const double distance = std::sqrt(distance_sq);
    const Vec3 n = branch / distance;
    const double overlap = touching - distance;
    // v_ij = v_i - v_j(image).
    Vec3 v_ij = velocity[pair.i] - velocity[pair.j];
    v_ij.x() -= frame.velocity_x(pair.image);
    const double normal_force = parameters_.stiffness * overlap + parameters_.damping * v_ij.dot(n);

    Contact contact;
    contact.i = pair.i;
    contact.j = pair.j;
    contact.separation.branch = branch;
    contact.separation.image = {pair.image[0], pair.image[1], pair.image[2]};
    contact.overlap = overlap;
    contact.normal_force = normal_force;
    if (with_friction) apply_friction(context, particles, p, n, v_ij, torque, contact);

    const Vec3 force_on_i = -normal_force * n + contact.tangential_force;
    force[pair.i] += force_on_i;
    force[pair.j] -= force_on_i;
    contacts.push_back(contact);
  }
}

void ContactForce::apply_friction(const ForceContext& context, const ParticleSystem& particles, std::size_t slot,
                                  const Vec3& n, const Vec3& v_ij, Vec3* torque, Contact& contact) {
  // |F_n| includes the dashpot, as LAMMPS gran/hooke/history takes it for the Coulomb bound.
  const double load = std::abs(contact.normal_force);
  // Critical load model: below (or at) F_CLM the contact is frictionless and forgets its spring.
  if (!(load > parameters_.critical_load)) {
    if (spring_held_[slot]) {
      spring_held_[slot] = 0;
      stretch_[slot] = Vec3::Zero();
    }
    return;
  }

  Vec3 stretch = spring_held_[slot] ? stretch_[slot] : Vec3::Zero();
  // (1) Bring the stored stretch into the current tangent plane, keeping its length (the
  // contact has turned since it was stored); one that is all along n has no direction left.
  const double stored = stretch.norm();
  if (stored > 0.0) {
    const Vec3 projected = stretch - n.dot(stretch) * n;
    const double length = projected.norm();
    stretch = length > 0.0 ? Vec3((stored / length) * projected) : Vec3::Zero();
  }
  const double a_i = particles.radius[contact.i];
  const double a_j = particles.radius[contact.j];
  // (2) Integrate the slip over the step (not at the module's initial evaluation, which starts
  // the run without a step having been taken).
  if (context.advance_history) {
    const Vec3 surface = v_ij + (a_i * particles.angular_velocity[contact.i] +
                                 a_j * particles.angular_velocity[contact.j]).cross(n);
    const Vec3 slip = surface - n.dot(surface) * n;
    stretch += context.timestep * slip;
  }
  // (3) The spring force on i.
  Vec3 tangential = -tangential_stiffness_ * stretch;
  // (4) Coulomb: on the cone the contact slides, and the spring is shortened to match.
  const double bound = parameters_.friction *
                       (parameters_.cap == FrictionCap::reduced ? load - parameters_.critical_load : load);
  const double magnitude = tangential.norm();
  if (magnitude > bound) {
    tangential *= bound / magnitude;
    stretch = tangential / -tangential_stiffness_;
    contact.state = ContactState::sliding;
  } else {
    contact.state = ContactState::sticking;
  }
  contact.tangential_force = tangential;
  contact.tangential_stretch = stretch;
  // The force acts at the contact point: lever a_i n from i's centre, -a_j n from j's (on which
  // the force is -F_t), so both torques are a n x F_t.
  const Vec3 n_cross_force = n.cross(tangential);
  torque[contact.i] += a_i * n_cross_force;
  torque[contact.j] += a_j * n_cross_force;
  stretch_[slot] = stretch;
  spring_held_[slot] = stretch != Vec3::Zero() ? 1 : 0;
}

std::vector<Contact> ContactForce::contacts() const {
  std::vector<Contact> all;
  for (const auto& list : contacts_) all.insert(all.end(), list.begin(), list.end());
  return all;
}

std::vector<TangentialSpring> ContactForce::tangential_springs(const ParticleSystem& particles) const {
  if (!frictional()) return {};
  if (springs_detached_) return {detached_.springs().begin(), detached_.springs().end()};
  std::vector<TangentialSpring> springs;
  for (std::size_t p = 0; p < slot_pairs_.size() && p < stretch_.size(); ++p) {
    if (!spring_held_[p]) continue;
    const std::uint64_t id_i = particles.id[slot_pairs_[p].i];
    const std::uint64_t id_j = particles.id[slot_pairs_[p].j];
    springs.push_back(id_i < id_j ? TangentialSpring{id_i, id_j, stretch_[p]}
                                  : TangentialSpring{id_j, id_i, Vec3(-stretch_[p])});
  }
  std::sort(springs.begin(), springs.end(), [](const TangentialSpring& a, const TangentialSpring& b) {
    return a.id_i < b.id_i || (a.id_i == b.id_i && a.id_j < b.id_j);
  });
  return springs;
}

void ContactForce::add_stress(const ForceContext& context, const ParticleSystem& particles,
                              StressParts& stress) const {
  (void)particles;
  Mat3 sum = Mat3::Zero();
  for (const auto& list : contacts_) {
    for (const Contact& contact : list) {
      const Vec3 force_on_i =
          -contact.normal_force * contact.separation.branch.normalized() + contact.tangential_force;
      sum += contact.separation.branch * force_on_i.transpose();
    }
  }
  stress.contact += 0.5 * (sum + sum.transpose()) / context.box.volume();
}

void ContactForce::describe_contacts(std::vector<ContactRecord>& records) const {
  for (const auto& list : contacts_) {
    records.reserve(records.size() + list.size());
    for (const Contact& contact : list) {
      ContactRecord record;
      record.i = contact.i;
      record.j = contact.j;
      record.branch = contact.separation.branch;
      record.image = contact.separation.image;
      record.overlap = contact.overlap;
      record.normal_contact = contact.normal_force;
      record.tangential = contact.tangential_force;
      record.state = contact.state;
      records.push_back(record);
    }
  }
}

void ContactForce::check_bounds(const BlowUpGuard& guard, const ParticleSystem& particles) const {
  const Contact* deepest = nullptr;
  double deepest_fraction = 0.0;
  for (std::size_t t = 0; t < deepest_.size(); ++t) {
    if (!deepest_[t]) continue;
    const Contact& contact = contacts_[t][*deepest_[t]];
    const double fraction = contact.overlap / (2.0 * std::min(particles.radius[contact.i], particles.radius[contact.j]));
    if (fraction > deepest_fraction) {
      deepest_fraction = fraction;
      deepest = &contact;
    }
  }
  if (!deepest) return;
  guard.check_overlap(particles.id[deepest->i], particles.id[deepest->j], deepest->overlap,
                      2.0 * std::min(particles.radius[deepest->i], particles.radius[deepest->j]));
}

}  // namespace thicket::physics
