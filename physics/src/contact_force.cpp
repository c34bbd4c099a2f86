#include "thicket/physics/contact_force.hpp"

#include "thicket/framework/vector_datasets.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Geometry>

#include "pair_ranges.hpp"
#include "thicket/physics/pair_dashpot.hpp"
#include "thicket/physics/pair_kernels.hpp"

namespace thicket::physics {

double damping_ratio_of_restitution(double restitution) {
  if (!(restitution >= 0.0 && restitution < 1.0)) {
    throw std::invalid_argument("damping_ratio_of_restitution: e must be in [0, 1)");
  }
  if (restitution == 0.0) return 1.0;
  const double log_e = std::log(restitution);
  return -log_e / std::sqrt(std::numbers::pi * std::numbers::pi + log_e * log_e);
}

ContactForce::ContactForce(const ContactParameters& parameters, std::size_t prefetch_from_particles, Loop loop)
    : parameters_(parameters),
      tangential_stiffness_(parameters.tangential_ratio * parameters.stiffness),
      prefetch_from_particles_(prefetch_from_particles),
      loop_(loop) {
  if (!(parameters.stiffness > 0.0) || !(parameters.damping >= 0.0) || !(parameters.damping_ratio >= 0.0) ||
      !std::isfinite(parameters.damping_ratio) || !(parameters.damping_per_mass >= 0.0) ||
      !std::isfinite(parameters.damping_per_mass)) {
    throw std::invalid_argument(
        "ContactForce: stiffness must be > 0, damping, damping_ratio and damping_per_mass >= 0 (the last two finite)");
  }
  if ((parameters.damping > 0.0 ? 1 : 0) + (parameters.damping_ratio > 0.0 ? 1 : 0) +
          (parameters.damping_per_mass > 0.0 ? 1 : 0) > 1) {
    throw std::invalid_argument(
        "ContactForce: at most one of a damping coefficient, a damping ratio and a damping per unit mass");
  }
  if (!(parameters.tangential_ratio > 0.0) || !std::isfinite(parameters.tangential_ratio) ||
      !(parameters.friction >= 0.0) || !std::isfinite(parameters.friction) || !(parameters.critical_load >= 0.0) ||
      !std::isfinite(parameters.critical_load)) {
    throw std::invalid_argument(
        "ContactForce: tangential_ratio must be > 0, friction and critical_load >= 0, all finite");
  }
}

bool ContactForce::restore_tangential_springs(std::span<const TangentialSpring> springs) {
  // A frictionless term keeps no history (and pays nothing for it).
  if (!frictional()) return false;
  detached_.restore(springs);
  springs_detached_ = true;
  return true;
}

void ContactForce::describe_timescales(TimescaleInputs& inputs) const {
  inputs.contact_stiffness = parameters_.stiffness;
  inputs.contact_damping = parameters_.damping;
  inputs.contact_damping_ratio = parameters_.damping_ratio;
  inputs.contact_damping_per_mass = parameters_.damping_per_mass;
}

void ContactForce::keep_held_springs(std::span<const NeighbourPair> pairs, const ParticleSystem& particles,
                                     ContactHistory& into) const {
  into.begin();
  for (std::size_t p = 0; p < pairs.size() && p < stretch_.size(); ++p) {
    if (spring_held_[p]) into.keep(particles.id[pairs[p].i], particles.id[pairs[p].j], stretch_[p]);
  }
  into.end();
}

void ContactForce::release_pairs(const ForceContext& context, const ParticleSystem& particles) {
  if (!frictional() || springs_detached_) return;
  keep_held_springs(context.pairs, particles, detached_);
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
  springs_detached_ = false;
  slot_pairs_ = context.pairs;
  slot_generation_ = context.pair_generation;
}

namespace {
// Pairs ahead whose j-side data the loop asks the cache for (the i side is sequential); 8 to
// 32 gave the same rate at 1e5 spheres.
constexpr std::size_t prefetch_distance = 16;

// The j-side data of the pair `prefetch_distance` pairs on, and (with friction: a non-null
// angular_velocity) its spring: the springs are in pair order, but read only for the touching
// pairs, gaps the hardware's stream detection misses (half of the friction's time at 1e5 spheres).
inline void prefetch_pair(std::uint32_t j, const Vec3* position, const double* radius, const Vec3* velocity,
                          Vec3* force, const Vec3* angular_velocity, Vec3* torque, Vec3* spring) {
  __builtin_prefetch(position + j);
  __builtin_prefetch(radius + j);
  __builtin_prefetch(velocity + j);
  __builtin_prefetch(force + j, 1);
  if (angular_velocity != nullptr) {
    __builtin_prefetch(angular_velocity + j);
    __builtin_prefetch(torque + j, 1);
    __builtin_prefetch(spring, 1);
  }
}
}  // namespace

void ContactForce::add_forces(const ForceContext& context, ParticleSystem& particles) {
  if (frictional()) attach_springs(context, particles);
  slot_pairs_ = context.pairs;
  frame_ = context.pair_frame();
  const std::size_t threads = context.buffers ? static_cast<std::size_t>(context.buffers->threads()) : 1;
  contacts_.resize(threads);
  deepest_.resize(threads);
  for (auto& list : contacts_) list.value.clear();
  for (auto& deepest : deepest_) deepest.value.reset();
  for (TouchingPairRider* rider : context.riders) rider->begin_touching(context, particles, threads);
  const bool prefetch = particles.size() >= prefetch_from_particles_;
  const bool in_lanes = loop_ == Loop::lanes;
  for_pair_ranges(context, particles, [&](int thread, std::size_t begin, std::size_t end, Vec3* force, Vec3* torque) {
    const auto t = static_cast<std::size_t>(thread);
    if (in_lanes && prefetch) {
      add_range_in_lanes<true>(context, particles, begin, end, force, torque, contacts_[t].value, deepest_[t].value,
                               thread);
    } else if (in_lanes) {
      add_range_in_lanes<false>(context, particles, begin, end, force, torque, contacts_[t].value, deepest_[t].value,
                                thread);
    } else if (prefetch) {
      add_range<true>(context, particles, begin, end, force, torque, contacts_[t].value, deepest_[t].value, thread);
    } else {
      add_range<false>(context, particles, begin, end, force, torque, contacts_[t].value, deepest_[t].value, thread);
    }
  });
}


// The pair loop is written out in scalars: Eigen's 2-wide packets do not fit 3-vectors, and
// the shuffles they need cost more than the arithmetic (callgrind, docs/benchmarks.md).
template <bool prefetch>
void ContactForce::add_range(const ForceContext& context, const ParticleSystem& particles, std::size_t begin,
                             std::size_t end, Vec3* force, Vec3* torque, std::vector<TouchingPair>& touching,
                             std::optional<std::size_t>& deepest, int thread) {
  // The frictionless fast path: no history is looked up, kept or updated.
  const bool with_friction = frictional();
  const PairFrame& frame = frame_;
  const Vec3* position = particles.position.data();
  const Vec3* velocity = particles.velocity.data();
  const double* radius = particles.radius.data();
  const double stiffness = parameters_.stiffness;
  const double damping = parameters_.damping;
  const double damping_ratio = parameters_.damping_ratio;
  const double damping_per_mass = parameters_.damping_per_mass;
  const bool per_pair_damping = damping_ratio > 0.0 || damping_per_mass > 0.0;
  const double* mass = particles.mass.data();
  // Locals, not members: the stores into force[] could alias members, and the compiler would
  // reload every member per pair.
  const NeighbourPair* pairs = context.pairs.data();
  std::uint8_t* spring_held = spring_held_.data();
  Vec3* stretch = stretch_.data();
  double deepest_fraction = 0.0;
  const Vec3* angular_velocity = particles.angular_velocity.data();
  for (std::size_t p = begin; p < end; ++p) {
    const NeighbourPair& pair = pairs[p];
    if (prefetch && p + prefetch_distance < end) {
      prefetch_pair(pairs[p + prefetch_distance].j, position, radius, velocity, force,
                    with_friction ? angular_velocity : nullptr, torque, stretch + p + prefetch_distance);
    }
    const Vec3 branch = frame.separation(position[pair.i], position[pair.j], pair.image);
    const double rx = branch.x();
    const double ry = branch.y();
    const double rz = branch.z();
    const double distance_sq = rx * rx + ry * ry + rz * rz;
    const double a_i = radius[pair.i];
    const double a_j = radius[pair.j];
    const double touching_distance = a_i + a_j;
    if (distance_sq >= touching_distance * touching_distance) {
      if (with_friction && spring_held[p]) {
        spring_held[p] = 0;
        stretch[p] = Vec3::Zero();
      }
      continue;
    }

    const double distance = std::sqrt(distance_sq);
    const double inverse = 1.0 / distance;
    const Vec3 n(rx * inverse, ry * inverse, rz * inverse);
    const double overlap = touching_distance - distance;
    const Vec3 v_ij = frame.relative_velocity(velocity[pair.i], velocity[pair.j], pair.image);
    // The masses are read only for a per-pair dashpot.
    const double pair_damping =
        per_pair_damping
            ? pair_dashpot(damping, damping_ratio, damping_per_mass, stiffness, reduced_mass(mass[pair.i], mass[pair.j]))
            : damping;
    const double normal_force =
        stiffness * overlap + pair_damping * (v_ij.x() * n.x() + v_ij.y() * n.y() + v_ij.z() * n.z());

    TouchingPair& contact = touching.emplace_back();
    contact.slot = static_cast<std::uint32_t>(p);
    contact.normal_force = normal_force;
    const Vec3 tangential = with_friction ? apply_friction(context, particles, p, pair.i, pair.j, n, v_ij,
                                                           normal_force, torque, contact.state)
                                          : Vec3::Zero();
    const double fx = tangential.x() - normal_force * n.x();
    const double fy = tangential.y() - normal_force * n.y();
    const double fz = tangential.z() - normal_force * n.z();
    Vec3& f_i = force[pair.i];
    Vec3& f_j = force[pair.j];
    f_i.x() += fx;
    f_i.y() += fy;
    f_i.z() += fz;
    f_j.x() -= fx;
    f_j.y() -= fy;
    f_j.z() -= fz;
    if (!context.riders.empty()) {
      const TouchingPairGeometry geometry{pair.i, pair.j, branch, n, v_ij};
      for (TouchingPairRider* rider : context.riders) rider->add_touching(particles, geometry, force, torque, thread);
    }

    const double fraction = overlap / (2.0 * std::min(a_i, a_j));
    if (fraction > deepest_fraction) {
      deepest_fraction = fraction;
      deepest = touching.size() - 1;
    }
  }
}

template <bool prefetch>
void ContactForce::add_range_in_lanes(const ForceContext& context, const ParticleSystem& particles,
                                      std::size_t begin, std::size_t end, Vec3* force, Vec3* torque,
                                      std::vector<TouchingPair>& touching, std::optional<std::size_t>& deepest,
                                      int thread) {
  // Three passes over batches of touching pairs: the screening, the springs of the pairs that
  // stopped touching and the gathering of the touching ones in scalars; their forces, friction
  // and new springs in SIMD lanes; their sums into the spheres, records and springs in pair
  // order, so each sphere's sum is added up in the scalar loop's order (add_range<>).
  const bool with_friction = frictional();
  const PairFrame& frame = frame_;
  const Vec3* position = particles.position.data();
  const Vec3* velocity = particles.velocity.data();
  const Vec3* angular_velocity = particles.angular_velocity.data();
  const double* radius = particles.radius.data();
  const double stiffness = parameters_.stiffness;
  const double damping = parameters_.damping;
  const double damping_ratio = parameters_.damping_ratio;
  const double damping_per_mass = parameters_.damping_per_mass;
  const bool per_pair_damping = damping_ratio > 0.0 || damping_per_mass > 0.0;
  const double* mass = particles.mass.data();
  const NeighbourPair* pairs = context.pairs.data();
  std::uint8_t* spring_held = spring_held_.data();
  Vec3* stretch = stretch_.data();
  const FrictionLaw friction_law = parameters_.friction_law();
  ContactLaw law;
  law.stiffness = stiffness;
  law.tangential_stiffness = tangential_stiffness_;
  law.timestep = context.timestep;
  law.advance_history = context.advance_history;
  law.with_friction = with_friction;
  law.friction = friction_law.friction;
  law.critical_load = friction_law.critical_load;
  law.reduced_cap = friction_law.cap == FrictionCap::reduced;
  double deepest_fraction = 0.0;
  ContactBatch batch;
  std::array<std::uint32_t, pair_batch_size> batch_slots;
  std::size_t count = 0;
  const auto flush = [&] {
    contact_kernel(law, batch, count);
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t p = batch_slots[k];
      const NeighbourPair& pair = pairs[p];
      TouchingPair& contact = touching.emplace_back();
      contact.slot = p;
      contact.normal_force = batch.normal_force[k];
      if (with_friction) {
        if (batch.state[k] == contact_state_frictionless) {
          contact.state = ContactState::frictionless;
          if (spring_held[p]) {
            spring_held[p] = 0;
            stretch[p] = Vec3::Zero();
          }
        } else {
          contact.state = batch.state[k] == contact_state_sliding ? ContactState::sliding : ContactState::sticking;
          const double a_i = batch.a_i[k];
          const double a_j = batch.a_j[k];
          Vec3& torque_i = torque[pair.i];
          Vec3& torque_j = torque[pair.j];
          torque_i.x() += a_i * batch.cx[k];
          torque_i.y() += a_i * batch.cy[k];
          torque_i.z() += a_i * batch.cz[k];
          torque_j.x() += a_j * batch.cx[k];
          torque_j.y() += a_j * batch.cy[k];
          torque_j.z() += a_j * batch.cz[k];
          const double sx = batch.sx[k];
          const double sy = batch.sy[k];
          const double sz = batch.sz[k];
          stretch[p] = Vec3(sx, sy, sz);
          spring_held[p] = (sx != 0.0 || sy != 0.0 || sz != 0.0) ? 1 : 0;
        }
      }
      Vec3& f_i = force[pair.i];
      Vec3& f_j = force[pair.j];
      f_i.x() += batch.fx[k];
      f_i.y() += batch.fy[k];
      f_i.z() += batch.fz[k];
      f_j.x() -= batch.fx[k];
      f_j.y() -= batch.fy[k];
      f_j.z() -= batch.fz[k];
      if (!context.riders.empty()) {
        // The riders' terms (multiple time steps) after the pair's contact force, as in the
        // scalar loop, with its n as the lanes computed it (the same operations).
        const double inverse = 1.0 / batch.distance[k];
        const Vec3 n(batch.rx[k] * inverse, batch.ry[k] * inverse, batch.rz[k] * inverse);
        const TouchingPairGeometry geometry{pair.i, pair.j, Vec3(batch.rx[k], batch.ry[k], batch.rz[k]), n,
                                            Vec3(batch.vx[k], batch.vy[k], batch.vz[k])};
        for (TouchingPairRider* rider : context.riders) rider->add_touching(particles, geometry, force, torque, thread);
      }
      const double overlap = batch.touching[k] - batch.distance[k];
      const double fraction = overlap / (2.0 * std::min(batch.a_i[k], batch.a_j[k]));
      if (fraction > deepest_fraction) {
        deepest_fraction = fraction;
        deepest = touching.size() - 1;
      }
    }
    count = 0;
  };
  for (std::size_t p = begin; p < end; ++p) {
    const NeighbourPair& pair = pairs[p];
    if (prefetch && p + prefetch_distance < end) {
      prefetch_pair(pairs[p + prefetch_distance].j, position, radius, velocity, force,
                    with_friction ? angular_velocity : nullptr, torque, stretch + p + prefetch_distance);
    }
    const Vec3 branch = frame.separation(position[pair.i], position[pair.j], pair.image);
    const double rx = branch.x();
    const double ry = branch.y();
    const double rz = branch.z();
    const double distance_sq = rx * rx + ry * ry + rz * rz;
    const double a_i = radius[pair.i];
    const double a_j = radius[pair.j];
    const double touching_distance = a_i + a_j;
    if (distance_sq >= touching_distance * touching_distance) {
      if (with_friction && spring_held[p]) {
        spring_held[p] = 0;
        stretch[p] = Vec3::Zero();
      }
      continue;
    }
    const Vec3 v_ij = frame.relative_velocity(velocity[pair.i], velocity[pair.j], pair.image);
    batch.rx[count] = rx;
    batch.ry[count] = ry;
    batch.rz[count] = rz;
    batch.distance[count] = std::sqrt(distance_sq);
    batch.touching[count] = touching_distance;
    batch.vx[count] = v_ij.x();
    batch.vy[count] = v_ij.y();
    batch.vz[count] = v_ij.z();
    // The masses are read only for a per-pair dashpot.
    batch.damping[count] =
        per_pair_damping
            ? pair_dashpot(damping, damping_ratio, damping_per_mass, stiffness, reduced_mass(mass[pair.i], mass[pair.j]))
            : damping;
    batch.a_i[count] = a_i;
    batch.a_j[count] = a_j;
    if (with_friction) {
      const Vec3& w_i = angular_velocity[pair.i];
      const Vec3& w_j = angular_velocity[pair.j];
      batch.wix[count] = w_i.x();
      batch.wiy[count] = w_i.y();
      batch.wiz[count] = w_i.z();
      batch.wjx[count] = w_j.x();
      batch.wjy[count] = w_j.y();
      batch.wjz[count] = w_j.z();
      const bool held = spring_held[p] != 0;
      const Vec3 stored = held ? stretch[p] : Vec3::Zero();
      batch.sx[count] = stored.x();
      batch.sy[count] = stored.y();
      batch.sz[count] = stored.z();
      batch.held[count] = held ? 1.0 : 0.0;
    }
    batch_slots[count] = static_cast<std::uint32_t>(p);
    if (++count == pair_batch_size) flush();
  }
  if (count > 0) flush();
}

Vec3 ContactForce::apply_friction(const ForceContext& context, const ParticleSystem& particles, std::size_t slot,
                                  std::uint32_t i, std::uint32_t j, const Vec3& n, const Vec3& v_ij,
                                  double normal_force, Vec3* torque, ContactState& state) {
  // The law (thicket/framework/friction_law.hpp) is the one observers measure against.
  const FrictionLaw law = parameters_.friction_law();
  // |F_n| includes the dashpot, as LAMMPS gran/hooke/history takes it for the Coulomb bound.
  const double load = std::abs(normal_force);
  // Critical load model: below (or at) F_CLM the contact is frictionless and forgets its spring.
  if (!law.active(load)) {
    if (spring_held_[slot]) {
      spring_held_[slot] = 0;
      stretch_[slot] = Vec3::Zero();
    }
    state = ContactState::frictionless;
    return Vec3::Zero();
  }
  const double nx = n.x();
  const double ny = n.y();
  const double nz = n.z();
  double sx = 0.0;
  double sy = 0.0;
  double sz = 0.0;
  if (spring_held_[slot]) {
    // (1) Bring the stored stretch into the current tangent plane, keeping its length (the
    // contact has turned since it was stored); one that is all along n has no direction left.
    const Vec3& stored = stretch_[slot];
    const double along = stored.x() * nx + stored.y() * ny + stored.z() * nz;
    const double px = stored.x() - along * nx;
    const double py = stored.y() - along * ny;
    const double pz = stored.z() - along * nz;
    const double stored_sq = stored.squaredNorm();
    const double projected_sq = px * px + py * py + pz * pz;
    if (projected_sq > 0.0) {
      const double scale = std::sqrt(stored_sq / projected_sq);
      sx = scale * px;
      sy = scale * py;
      sz = scale * pz;
    }
  }
  const double a_i = particles.radius[i];
  const double a_j = particles.radius[j];
  // (2) Integrate the slip over the step (not at the module's initial evaluation, which starts
  // the run without a step having been taken): the surface velocity v_ij + (a_i w_i + a_j w_j) x n,
  // tangential part.
  if (context.advance_history) {
    const Vec3& w_i = particles.angular_velocity[i];
    const Vec3& w_j = particles.angular_velocity[j];
    const double wx = a_i * w_i.x() + a_j * w_j.x();
    const double wy = a_i * w_i.y() + a_j * w_j.y();
    const double wz = a_i * w_i.z() + a_j * w_j.z();
    const double ux = v_ij.x() + (wy * nz - wz * ny);
    const double uy = v_ij.y() + (wz * nx - wx * nz);
    const double uz = v_ij.z() + (wx * ny - wy * nx);
    const double along = ux * nx + uy * ny + uz * nz;
    const double dt = context.timestep;
    sx += dt * (ux - along * nx);
    sy += dt * (uy - along * ny);
    sz += dt * (uz - along * nz);
  }
  // (3) The spring force on i.
  const double k_t = tangential_stiffness_;
  double tx = -k_t * sx;
  double ty = -k_t * sy;
  double tz = -k_t * sz;
  // (4) Coulomb: on the cone the contact slides, and the spring is shortened to match.
  const double bound = law.bound(load);
  const double magnitude_sq = tx * tx + ty * ty + tz * tz;
  if (magnitude_sq > bound * bound) {
    const double scale = bound / std::sqrt(magnitude_sq);
    tx *= scale;
    ty *= scale;
    tz *= scale;
    sx = tx / -k_t;
    sy = ty / -k_t;
    sz = tz / -k_t;
    state = ContactState::sliding;
  } else {
    state = ContactState::sticking;
  }
  // The force acts at the contact point: lever a_i n from i's centre, -a_j n from j's (on which
  // the force is -F_t), so both torques are a n x F_t.
  const double cx = ny * tz - nz * ty;
  const double cy = nz * tx - nx * tz;
  const double cz = nx * ty - ny * tx;
  Vec3& torque_i = torque[i];
  Vec3& torque_j = torque[j];
  torque_i.x() += a_i * cx;
  torque_i.y() += a_i * cy;
  torque_i.z() += a_i * cz;
  torque_j.x() += a_j * cx;
  torque_j.y() += a_j * cy;
  torque_j.z() += a_j * cz;
  stretch_[slot] = Vec3(sx, sy, sz);
  spring_held_[slot] = (sx != 0.0 || sy != 0.0 || sz != 0.0) ? 1 : 0;
  return {tx, ty, tz};
}

Contact ContactForce::expand(const TouchingPair& touching, const ParticleSystem& particles) const {
  const NeighbourPair& pair = slot_pairs_[touching.slot];
  Contact contact;
  contact.i = pair.i;
  contact.j = pair.j;
  // The same function of the same positions as in add_range: the branch the force used, bit for bit.
  contact.separation.branch = frame_.separation(particles.position[pair.i], particles.position[pair.j], pair.image);
  contact.separation.image = {pair.image[0], pair.image[1], pair.image[2]};
  contact.overlap = particles.radius[pair.i] + particles.radius[pair.j] - std::sqrt(contact.separation.branch.squaredNorm());
  contact.normal_force = touching.normal_force;
  contact.state = touching.state;
  if (frictional() && touching.state != ContactState::frictionless) {
    // The slot holds s = -F_t/k_t as the force loop left it (the capped spring on the cone), so
    // this is the force it applied, to the rounding of one multiplication.
    contact.tangential_stretch = stretch_[touching.slot];
    contact.tangential_force = -tangential_stiffness_ * contact.tangential_stretch;
  }
  return contact;
}

void ContactForce::set_stiffness(double stiffness) {
  if (!(stiffness > 0.0) || !std::isfinite(stiffness)) {
    throw std::invalid_argument("ContactForce: stiffness must be positive and finite");
  }
  // F_t = -k_t s is kept: s scales as 1/k_t (the slots and the springs held by ids alike).
  const double factor = parameters_.stiffness / stiffness;
  for (Vec3& stretch : stretch_) stretch *= factor;
  detached_.scale(factor);
  parameters_.stiffness = stiffness;
  tangential_stiffness_ = parameters_.tangential_ratio * stiffness;
}

OverlapSample ContactForce::overlap_sample(const ParticleSystem& particles) const {
  // From the positions and pair list of the last evaluation, as expand() does; one pass over
  // the contacts, made only while a stiffness rule is measuring.
  OverlapSample sample;
  for (const auto& list : contacts_) {
    for (const TouchingPair& touching : list.value) {
      const NeighbourPair& pair = slot_pairs_[touching.slot];
      const Vec3 branch = frame_.separation(particles.position[pair.i], particles.position[pair.j], pair.image);
      const double overlap = particles.radius[pair.i] + particles.radius[pair.j] - std::sqrt(branch.squaredNorm());
      ++sample.contacts;
      sample.overlap_sum += overlap;
      sample.largest_overlap = std::max(sample.largest_overlap, overlap);
    }
  }
  return sample;
}

std::vector<Contact> ContactForce::contacts(const ParticleSystem& particles) const {
  std::vector<Contact> all;
  for (const auto& list : contacts_) {
    for (const TouchingPair& touching : list.value) all.push_back(expand(touching, particles));
  }
  return all;
}

std::vector<TangentialSpring> ContactForce::tangential_springs(const ParticleSystem& particles) const {
  if (!frictional()) return {};
  if (springs_detached_) return {detached_.springs().begin(), detached_.springs().end()};
  ContactHistory held;  // the canonical form and order the history gives them
  keep_held_springs(slot_pairs_, particles, held);
  return {held.springs().begin(), held.springs().end()};
}

void ContactForce::add_stress(const ForceContext& context, const ParticleSystem& particles,
                              StressParts& stress) const {
  Mat3 sum = Mat3::Zero();
  for (const auto& list : contacts_) {
    for (const TouchingPair& touching : list.value) {
      const Contact contact = expand(touching, particles);
      const Vec3 force_on_i =
          -contact.normal_force * contact.separation.branch.normalized() + contact.tangential_force;
      sum += contact.separation.branch * force_on_i.transpose();
    }
  }
  stress.contact += 0.5 * (sum + sum.transpose()) / context.box.volume();
}

void ContactForce::describe_contacts(const ParticleSystem& particles, std::vector<ContactRecord>& records) const {
  for (const auto& list : contacts_) {
    records.reserve(records.size() + list.value.size());
    for (const TouchingPair& touching : list.value) {
      const Contact contact = expand(touching, particles);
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
  std::optional<Contact> deepest;
  double deepest_fraction = 0.0;
  for (std::size_t t = 0; t < deepest_.size(); ++t) {
    if (!deepest_[t].value) continue;
    const Contact contact = expand(contacts_[t].value[*deepest_[t].value], particles);
    const double fraction = contact.overlap / (2.0 * std::min(particles.radius[contact.i], particles.radius[contact.j]));
    if (fraction > deepest_fraction) {
      deepest_fraction = fraction;
      deepest = contact;
    }
  }
  if (!deepest) return;
  guard.check_overlap(particles.id[deepest->i], particles.id[deepest->j], deepest->overlap,
                      2.0 * std::min(particles.radius[deepest->i], particles.radius[deepest->j]));
}

void ContactForce::write_checkpoint(Sink& state, const ParticleSystem& particles) const {
  write_value(state, "stiffness", parameters_.stiffness);
  const std::vector<TangentialSpring> springs = tangential_springs(particles);
  std::vector<std::int64_t> ids;
  std::vector<Vec3> stretch;
  for (const TangentialSpring& spring : springs) {
    ids.insert(ids.end(), {static_cast<std::int64_t>(spring.id_i), static_cast<std::int64_t>(spring.id_j)});
    stretch.push_back(spring.stretch);
  }
  state.write("spring_ids", std::span<const std::int64_t>(ids), {springs.size(), 2});
  write_vectors(state, "spring_stretch", stretch);
}

void ContactForce::read_checkpoint(const StateReader& state) {
  // The stiffness first: set_stiffness rescales the springs it holds, and the restored ones are
  // already those of the restored k_n.
  set_stiffness(state.real("stiffness"));
  const std::vector<std::int64_t> ids = state.integers("spring_ids");
  const std::vector<Vec3> stretch = state.vectors("spring_stretch");
  if (ids.size() != 2 * stretch.size()) throw std::runtime_error(state.path() + ": the springs' ids and stretches disagree");
  std::vector<TangentialSpring> springs(stretch.size());
  for (std::size_t s = 0; s < springs.size(); ++s) {
    springs[s] = {static_cast<std::uint64_t>(ids[2 * s]), static_cast<std::uint64_t>(ids[2 * s + 1]), stretch[s]};
  }
  // Found again by ids at the next add_forces, as after a neighbour-list rebuild.
  restore_tangential_springs(springs);
}

}  // namespace thicket::physics
