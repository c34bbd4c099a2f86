#include "thicket/physics/contact_force.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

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
  if (frictional()) history_.restore(springs);
}

void ContactForce::add_forces(const ForceContext& context, ParticleSystem& particles) {
  contacts_.clear();
  deepest_.reset();
  // The frictionless fast path: no history is looked up, kept or updated.
  const bool with_friction = frictional();
  if (with_friction) history_.begin();
  double deepest_fraction = 0.0;
  for (const NeighbourPair& pair : context.pairs) {
    const double a_i = particles.radius[pair.i];
    const double a_j = particles.radius[pair.j];
    const MinimumImage separation = context.box.minimum_image(particles.position[pair.i], particles.position[pair.j]);
    const double distance_sq = separation.branch.squaredNorm();
    const double touching = a_i + a_j;
    if (distance_sq >= touching * touching) continue;

    const double distance = std::sqrt(distance_sq);
    const Vec3 n = separation.branch / distance;
    const double overlap = touching - distance;
    // v_ij = v_i - v_j(image) = -(v_j(image) - v_i).
    const Vec3 v_ij = -context.box.relative_velocity(particles.velocity[pair.i], particles.velocity[pair.j],
                                                     separation.image);
    const double normal_force = parameters_.stiffness * overlap + parameters_.damping * v_ij.dot(n);

    Contact contact;
    contact.i = pair.i;
    contact.j = pair.j;
    contact.separation = separation;
    contact.overlap = overlap;
    contact.normal_force = normal_force;
    if (with_friction) apply_friction(context, particles, n, v_ij, contact);

    const Vec3 force_on_i = -normal_force * n + contact.tangential_force;
    particles.force[pair.i] += force_on_i;
    particles.force[pair.j] -= force_on_i;
    contacts_.push_back(contact);

    const double fraction = overlap / (2.0 * std::min(a_i, a_j));
    if (fraction > deepest_fraction) {
      deepest_fraction = fraction;
      deepest_ = contacts_.size() - 1;
    }
  }
  if (with_friction) history_.end();
}

void ContactForce::apply_friction(const ForceContext& context, ParticleSystem& particles, const Vec3& n,
                                  const Vec3& v_ij, Contact& contact) {
  // |F_n| includes the dashpot, as LAMMPS gran/hooke/history takes it for the Coulomb bound.
  const double load = std::abs(contact.normal_force);
  // Critical load model: below (or at) F_CLM the contact is frictionless and forgets its spring.
  if (!(load > parameters_.critical_load)) return;

  const std::uint64_t id_i = particles.id[contact.i];
  const std::uint64_t id_j = particles.id[contact.j];
  Vec3 stretch = history_.find(id_i, id_j);
  // (1) Bring the stored stretch into the current tangent plane, keeping its length (the
  // contact has turned since it was stored); one that is all along n has no direction left.
  const double stored = stretch.norm();
  if (stored > 0.0) {
    const Vec3 projected = stretch - n.dot(stretch) * n;
    const double length = projected.norm();
    stretch = length > 0.0 ? Vec3((stored / length) * projected) : Vec3::Zero();
  }
  // (2) Integrate the slip over the step (not at the module's initial evaluation, which starts
  // the run without a step having been taken).
  if (context.advance_history) {
    const double a_i = particles.radius[contact.i];
    const double a_j = particles.radius[contact.j];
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
  particles.torque[contact.i] += particles.radius[contact.i] * n_cross_force;
  particles.torque[contact.j] += particles.radius[contact.j] * n_cross_force;
  if (stretch != Vec3::Zero()) history_.keep(id_i, id_j, stretch);
}

void ContactForce::add_stress(const ForceContext& context, const ParticleSystem& particles,
                              StressParts& stress) const {
  (void)particles;
  Mat3 sum = Mat3::Zero();
  for (const Contact& contact : contacts_) {
    const Vec3 force_on_i = -contact.normal_force * contact.separation.branch.normalized() + contact.tangential_force;
    sum += contact.separation.branch * force_on_i.transpose();
  }
  stress.contact += 0.5 * (sum + sum.transpose()) / context.box.volume();
}

void ContactForce::describe_contacts(std::vector<ContactRecord>& records) const {
  records.reserve(records.size() + contacts_.size());
  for (const Contact& contact : contacts_) {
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

void ContactForce::check_bounds(const BlowUpGuard& guard, const ParticleSystem& particles) const {
  if (!deepest_) return;
  const Contact& contact = contacts_[*deepest_];
  guard.check_overlap(particles.id[contact.i], particles.id[contact.j], contact.overlap,
                      2.0 * std::min(particles.radius[contact.i], particles.radius[contact.j]));
}

}  // namespace thicket::physics
