#include "thicket/physics/contact_force.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace thicket::physics {

ContactForce::ContactForce(const ContactParameters& parameters) : parameters_(parameters) {
  if (!(parameters.stiffness > 0.0) || !(parameters.damping >= 0.0)) {
    throw std::invalid_argument("ContactForce: stiffness must be > 0 and damping >= 0");
  }
}

void ContactForce::add_forces(const ForceContext& context, ParticleSystem& particles) {
  contacts_.clear();
  deepest_.reset();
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
    const Vec3 force_on_i = -normal_force * n;
    particles.force[pair.i] += force_on_i;
    particles.force[pair.j] -= force_on_i;

    Contact contact;
    contact.i = pair.i;
    contact.j = pair.j;
    contact.separation = separation;
    contact.overlap = overlap;
    contact.normal_force = normal_force;
    contacts_.push_back(contact);

    const double fraction = overlap / (2.0 * std::min(a_i, a_j));
    if (fraction > deepest_fraction) {
      deepest_fraction = fraction;
      deepest_ = contacts_.size() - 1;
    }
  }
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
