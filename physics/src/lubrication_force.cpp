#include "thicket/physics/lubrication_force.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "pair_ranges.hpp"
#include "thicket/framework/state_reader.hpp"
#include "thicket/framework/vector_datasets.hpp"
#include "thicket/physics/pair_kernels.hpp"

namespace thicket::physics {

LubricationForce::LubricationForce(const LubricationParameters& parameters, double largest_radius)
    : parameters_(parameters), reach_(parameters.gap_max * largest_radius) {
  if (!(parameters.viscosity > 0.0)) throw std::invalid_argument("LubricationForce: viscosity must be positive");
  if (!(parameters.gap_min > 0.0 && parameters.gap_min < parameters.gap_max)) {
    throw std::invalid_argument("LubricationForce: need 0 < gap_min < gap_max");
  }
  if (!(largest_radius > 0.0)) throw std::invalid_argument("LubricationForce: largest radius must be positive");
}

void LubricationForce::prepare_coefficients(const ForceContext& context, const ParticleSystem& particles) {
  if (coefficients_generation_ == context.pair_generation && !species_radius_.empty()) return;
  coefficients_generation_ = context.pair_generation;
  std::size_t species = 0;
  for (const std::uint8_t s : particles.species) species = std::max<std::size_t>(species, s + 1u);
  species_radius_.assign(species, -1.0);  // -1: no sphere of that species, so no pair matches
  for (std::size_t k = 0; k < particles.size(); ++k) {
    if (species_radius_[particles.species[k]] < 0.0) species_radius_[particles.species[k]] = particles.radius[k];
  }
  coefficients_.assign(species * species, LubricationCoefficients{});
  at_gap_min_.assign(species * species, LubricationResistance{});
  for (std::size_t s = 0; s < species; ++s) {
    for (std::size_t t = 0; t < species; ++t) {
      if (species_radius_[s] > 0.0 && species_radius_[t] > 0.0) {
        const LubricationCoefficients c = lubrication_coefficients(parameters_.model, parameters_.viscosity,
                                                                   species_radius_[s], species_radius_[t]);
        coefficients_[s * species + t] = c;
        // h_min as the force loop computes it: gap_min times 0.5 (a_i + a_j).
        at_gap_min_[s * species + t] = resistance_at(c, parameters_.gap_min * c.mean_radius);
      }
    }
  }
}

void LubricationForce::add_forces(const ForceContext& context, ParticleSystem& particles) {
  prepare_coefficients(context, particles);
  const std::size_t threads = context.buffers ? static_cast<std::size_t>(context.buffers->threads()) : 1;
  // A whole evaluation replaces both parts' records; a part's only its own.
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const bool replaced = context.part == PairPart::all || (k == 1) == (context.part == PairPart::touching);
    if (!replaced) continue;
    pairs_[k].resize(threads);
    for (auto& list : pairs_[k]) list.value.clear();
  }
  if (implicit()) {
    collect_squeezed_pairs(context, particles);
    if (parameters_.model == LubricationModel::normal) return;  // the squeeze is all of it
  }
  auto& records = pairs_[context.part == PairPart::touching ? 1 : 0];
  for_pair_ranges(context, particles, [&](int thread, std::size_t begin, std::size_t end, Vec3* force, Vec3* torque) {
    add_range(context, particles, begin, end, force, torque, records[static_cast<std::size_t>(thread)].value);
  });
}

void LubricationForce::begin_touching(const ForceContext& context, const ParticleSystem& particles,
                                      std::size_t threads) {
  prepare_coefficients(context, particles);
  pairs_[1].resize(threads);
  for (auto& list : pairs_[1]) list.value.clear();
  keep_records_ = context.keep_records;
}

namespace {
// Whether the pair's gap-free coefficients are the table's: its radii are those of its species
// (always, for spheres made from the scene's diameters).
bool tabled_pair(const double* species_radius, std::size_t species_count, std::uint8_t s_i, std::uint8_t s_j,
                 double a_i, double a_j) {
  return s_i < species_count && s_j < species_count && species_radius[s_i] == a_i && species_radius[s_j] == a_j;
}

// A pair's resistances at its h_eff: the gap-free coefficients from the table when its radii
// are its species' (always, for spheres made from the scene's diameters), else computed here
// (the same numbers); at h_min (the touching pairs among them) the table's resistances there.
struct PairResistances {
  const double* species_radius;
  std::size_t species_count;
  const LubricationCoefficients* table;
  const LubricationResistance* table_at_gap_min;
  LubricationModel model;
  double viscosity;

  [[nodiscard]] LubricationResistance of(std::uint8_t s_i, std::uint8_t s_j, double a_i, double a_j, bool at_gap_min,
                                         double effective_gap) const {
    const bool tabled = tabled_pair(species_radius, species_count, s_i, s_j, a_i, a_j);
    const std::size_t entry = s_i * species_count + s_j;
    if (tabled && at_gap_min) return table_at_gap_min[entry];
    if (tabled) return resistance_at(table[entry], effective_gap);
    return lubrication_resistance(model, viscosity, a_i, a_j, effective_gap);
  }
};
}  // namespace

Vec3 LubricationForce::add_touching_pair_force(const ParticleSystem& particles, const TouchingPairGeometry& pair,
                                               Vec3* force) const {
  // A touching pair is at h_min: the resistances of its sizes there, as add_range_in_lanes
  // takes them.
  const double a_i = particles.radius[pair.i];
  const double a_j = particles.radius[pair.j];
  const std::uint8_t s_i = particles.species[pair.i];
  const std::uint8_t s_j = particles.species[pair.j];
  const std::size_t species_count = species_radius_.size();
  const bool tabled = tabled_pair(species_radius_.data(), species_count, s_i, s_j, a_i, a_j);
  // Only the normal resistance (the touching part): S (+ X), -(S + X)(v_ij . n) n.
  const double normal_resistance =
      tabled ? at_gap_min_[s_i * species_count + s_j].normal()
             : lubrication_resistance(parameters_.model, parameters_.viscosity, a_i, a_j,
                                      parameters_.gap_min * (0.5 * (a_i + a_j)))
                   .normal();
  const Vec3& n = pair.normal;
  const Vec3& v_ij = pair.relative_velocity;
  const double approach = v_ij.x() * n.x() + v_ij.y() * n.y() + v_ij.z() * n.z();
  const double magnitude = -normal_resistance * approach;
  const Vec3 force_on_i(magnitude * n.x(), magnitude * n.y(), magnitude * n.z());
  force[pair.i] += force_on_i;
  force[pair.j] -= force_on_i;
  return force_on_i;
}

void LubricationForce::add_touching(const ParticleSystem& particles, const TouchingPairGeometry& pair, Vec3* force,
                                    Vec3* torque, int thread) {
  const Vec3 force_on_i = add_touching_pair_force(particles, pair, force);
  (void)torque;
  if (keep_records_) pairs_[1][static_cast<std::size_t>(thread)].value.push_back({pair.i, pair.j, pair.branch, force_on_i, true});
}

void LubricationForce::add_range(const ForceContext& context, const ParticleSystem& particles, std::size_t begin,
                                 std::size_t end, Vec3* force, Vec3* torque,
                                 std::vector<LubricatedPair>& lubricated) const {
  if (context.part != PairPart::touching) {
    add_range_in_lanes(context, particles, begin, end, force, torque, lubricated);
    return;
  }
  // The touching part in its own pass (multiple time steps with no contact loop to ride): each
  // touching pair's normal resistance, as a rider adds it.
  const PairFrame frame = context.pair_frame();
  const Vec3* position = particles.position.data();
  const Vec3* velocity = particles.velocity.data();
  const double* radius = particles.radius.data();
  const NeighbourPair* pairs = context.pairs.data();  // a local: see ContactForce::add_range
  for (std::size_t p = begin; p < end; ++p) {
    const NeighbourPair& pair = pairs[p];
    const double touching = radius[pair.i] + radius[pair.j];
    const Vec3 branch = frame.separation(position[pair.i], position[pair.j], pair.image);
    const double rx = branch.x();
    const double ry = branch.y();
    const double rz = branch.z();
    const double distance_sq = rx * rx + ry * ry + rz * rz;
    if (!(distance_sq < touching * touching)) continue;  // as ContactForce decides it
    const double inverse = 1.0 / std::sqrt(distance_sq);
    const TouchingPairGeometry geometry{pair.i, pair.j, branch, Vec3(rx * inverse, ry * inverse, rz * inverse),
                                        frame.relative_velocity(velocity[pair.i], velocity[pair.j], pair.image)};
    lubricated.push_back({pair.i, pair.j, branch, add_touching_pair_force(particles, geometry, force), true});
  }
}

namespace {
// The pairs of a batch as the records and the accumulation need them.
struct BatchPair {
  std::uint32_t i;
  std::uint32_t j;
  bool touching;
};
}  // namespace

void LubricationForce::add_range_in_lanes(const ForceContext& context, const ParticleSystem& particles,
                                          std::size_t begin, std::size_t end, Vec3* force, Vec3* torque,
                                          std::vector<LubricatedPair>& lubricated) const {
  // The whole model, or its part apart, in three passes over batches of pairs: the geometry and each pair's
  // resistances in scalars (the pairs beyond h_max are dropped, the logarithm is libm's), the
  // forces (and torques) in SIMD lanes (full_ or normal_lubrication_kernel), and their sums into
  // the spheres' in pair order, so each sphere's sum is added up in the order of the scalar loop.
  const bool full = parameters_.model == LubricationModel::full;
  const PairFrame frame = context.pair_frame();
  const Vec3* position = particles.position.data();
  const Vec3* velocity = particles.velocity.data();
  const Vec3* angular_velocity = particles.angular_velocity.data();
  const double* radius = particles.radius.data();
  const double gap_max = parameters_.gap_max;
  const double gap_min = parameters_.gap_min;
  const NeighbourPair* pairs = context.pairs.data();
  const std::uint8_t* species = particles.species.data();
  const PairResistances resistances{species_radius_.data(), species_radius_.size(), coefficients_.data(),
                                    at_gap_min_.data(), parameters_.model, parameters_.viscosity};
  LubricationBatch batch;
  std::array<BatchPair, pair_batch_size> batch_pairs;
  std::size_t count = 0;
  const auto flush = [&] {
    if (full) {
      full_lubrication_kernel(batch, count);
    } else {
      normal_lubrication_kernel(batch, count);
    }
    for (std::size_t k = 0; k < count; ++k) {
      const BatchPair& pair = batch_pairs[k];
      if (full) {
        Vec3& t_i = torque[pair.i];
        t_i.x() += batch.tix[k];
        t_i.y() += batch.tiy[k];
        t_i.z() += batch.tiz[k];
        Vec3& t_j = torque[pair.j];
        t_j.x() += batch.tjx[k];
        t_j.y() += batch.tjy[k];
        t_j.z() += batch.tjz[k];
      }
      const double fx = batch.fx[k];
      const double fy = batch.fy[k];
      const double fz = batch.fz[k];
      Vec3& f_i = force[pair.i];
      f_i.x() += fx;
      f_i.y() += fy;
      f_i.z() += fz;
      Vec3& f_j = force[pair.j];
      f_j.x() -= fx;
      f_j.y() -= fy;
      f_j.z() -= fz;
      lubricated.push_back(
          {pair.i, pair.j, Vec3(batch.rx[k], batch.ry[k], batch.rz[k]), Vec3(fx, fy, fz), pair.touching});
    }
    count = 0;
  };
  for (std::size_t p = begin; p < end; ++p) {
    const NeighbourPair& pair = pairs[p];
    const double a_i = radius[pair.i];
    const double a_j = radius[pair.j];
    const double touching = a_i + a_j;
    const double mean_radius = 0.5 * touching;
    const double reach = touching + gap_max * mean_radius;
    const Vec3 branch = frame.separation(position[pair.i], position[pair.j], pair.image);
    const double rx = branch.x();
    const double ry = branch.y();
    const double rz = branch.z();
    const double distance_sq = rx * rx + ry * ry + rz * rz;
    if (distance_sq >= reach * reach) continue;  // h >= h_max: cut to zero, no shift
    const bool is_touching = distance_sq < touching * touching;  // as ContactForce decides it
    // The part `apart` (multiple time steps) leaves the touching pairs' normal resistance to the
    // substeps: their rest in the `full` model, nothing of them in `normal`; the implicit
    // squeeze leaves every pair's to add_implicit_forces.
    const bool whole = !(implicit() || (context.part == PairPart::apart && is_touching));
    if (!whole && !full) continue;
    const double distance = std::sqrt(distance_sq);
    const double regularised_gap = gap_min * mean_radius;
    const bool at_gap_min = !(distance - touching > regularised_gap);
    const double effective_gap = at_gap_min ? regularised_gap : distance - touching;
    const LubricationResistance resistance =
        resistances.of(species[pair.i], species[pair.j], a_i, a_j, at_gap_min, effective_gap);
    const Vec3 v_ij = frame.relative_velocity(velocity[pair.i], velocity[pair.j], pair.image);
    batch.rx[count] = rx;
    batch.ry[count] = ry;
    batch.rz[count] = rz;
    batch.distance[count] = distance;
    batch.vx[count] = v_ij.x();
    batch.vy[count] = v_ij.y();
    batch.vz[count] = v_ij.z();
    if (full) {
      const Vec3& w_i = angular_velocity[pair.i];
      const Vec3& w_j = angular_velocity[pair.j];
      batch.wix[count] = w_i.x();
      batch.wiy[count] = w_i.y();
      batch.wiz[count] = w_i.z();
      batch.wjx[count] = w_j.x();
      batch.wjy[count] = w_j.y();
      batch.wjz[count] = w_j.z();
      batch.normal[count] = resistance.normal();
      batch.shear[count] = resistance.shear;
      batch.pump_i[count] = resistance.pump_i;
      batch.pump_j[count] = resistance.pump_j;
      batch.rotation_i[count] = resistance.rotation_i;
      batch.rotation_j[count] = resistance.rotation_j;
      batch.rotation_ij[count] = resistance.rotation_ij;
    } else {
      batch.normal[count] = resistance.squeeze;  // the `normal` model: S alone
    }
    batch.whole[count] = whole ? 1.0 : 0.0;
    // "Touching" by the test ContactForce uses, so the records of the same pairs are annotated.
    batch_pairs[count] = {pair.i, pair.j, is_touching};
    if (++count == pair_batch_size) flush();
  }
  if (count > 0) flush();
}

void LubricationForce::collect_squeezed_pairs(const ForceContext& context, const ParticleSystem& particles) {
  // The pairs within reach, with the geometry and the normal resistance (S, + X in `full`) at
  // h_eff as add_range_in_lanes takes them; one list, in pair order (the solve is one system).
  const PairFrame frame = context.pair_frame();
  const Vec3* position = particles.position.data();
  const double* radius = particles.radius.data();
  const std::uint8_t* species = particles.species.data();
  const PairResistances resistances{species_radius_.data(), species_radius_.size(), coefficients_.data(),
                                    at_gap_min_.data(), parameters_.model, parameters_.viscosity};
  std::vector<LubricatedPair>& records = pairs_[1].front().value;
  squeezed_.clear();
  for (const NeighbourPair& pair : context.pairs) {
    const double a_i = radius[pair.i];
    const double a_j = radius[pair.j];
    const double touching = a_i + a_j;
    const double mean_radius = 0.5 * touching;
    const double reach = touching + parameters_.gap_max * mean_radius;
    const Vec3 branch = frame.separation(position[pair.i], position[pair.j], pair.image);
    const double distance_sq = branch.squaredNorm();
    if (distance_sq >= reach * reach) continue;  // h >= h_max: cut to zero, no shift
    const double distance = std::sqrt(distance_sq);
    const double regularised_gap = parameters_.gap_min * mean_radius;
    const bool at_gap_min = !(distance - touching > regularised_gap);
    const double effective_gap = at_gap_min ? regularised_gap : distance - touching;
    const double resistance =
        resistances.of(species[pair.i], species[pair.j], a_i, a_j, at_gap_min, effective_gap).normal();
    const Vec3 normal = branch / distance;
    // v_ij = v_i - v_j + (the image's velocity term), so v_ij . n = n . (v_i - v_j) + s.
    const double image_approach = normal.dot(frame.relative_velocity(Vec3::Zero(), Vec3::Zero(), pair.image));
    squeezed_.push_back({pair.i, pair.j, normal, resistance, image_approach});
    records.push_back({pair.i, pair.j, branch, Vec3::Zero(), distance_sq < touching * touching});
  }
}

void LubricationForce::add_implicit_forces(const ForceContext& context, ParticleSystem& particles) {
  if (!implicit()) return;
  // Bounded: conjugate gradients end in at most 3N steps in exact arithmetic; far fewer here.
  constexpr std::int64_t max_iterations = 1000;
  const bool guess = last_change_generation_ == context.pair_generation && last_change_.size() == particles.size();
  last_solve_ = solve_squeeze(squeezed_, particles.mass, particles.velocity, particles.force, context.timestep,
                              parameters_.squeeze_tolerance, max_iterations, solved_velocity_,
                              guess ? std::span<const Vec3>(last_change_) : std::span<const Vec3>{});
  last_change_.resize(particles.size());
  for (std::size_t k = 0; k < particles.size(); ++k) last_change_[k] = solved_velocity_[k] - particles.velocity[k];
  last_change_generation_ = context.pair_generation;
  largest_iterations_ = std::max(largest_iterations_, last_solve_.iterations);
  std::vector<LubricatedPair>& records = pairs_[1].front().value;
  for (std::size_t k = 0; k < squeezed_.size(); ++k) {
    const SqueezedPair& pair = squeezed_[k];
    const Vec3 force_on_i = squeeze_force_on_i(pair, solved_velocity_);
    particles.force[pair.i] += force_on_i;
    particles.force[pair.j] -= force_on_i;
    records[k].force_on_i = force_on_i;
  }
}

void LubricationForce::write_checkpoint(Sink& state, const ParticleSystem& particles) const {
  (void)particles;
  if (!implicit()) return;
  write_vectors(state, "squeeze_guess", last_change_);
  write_value(state, "squeeze_guess_generation", last_change_generation_);
  write_value(state, "squeeze_iterations_largest", largest_iterations_);
  write_value(state, "squeeze_iterations_last", last_solve_.iterations);
}

void LubricationForce::read_checkpoint(const StateReader& state) {
  if (!implicit()) return;
  last_change_ = state.vectors("squeeze_guess");
  last_change_generation_ = state.integer("squeeze_guess_generation");
  largest_iterations_ = state.integer("squeeze_iterations_largest");
  last_solve_.iterations = state.integer("squeeze_iterations_last");
}

std::vector<std::pair<std::string, double>> LubricationForce::figures() const {
  if (!implicit()) return {};
  return {{"squeeze_iterations_largest", static_cast<double>(largest_iterations_)},
          {"squeeze_iterations_last", static_cast<double>(last_solve_.iterations)}};
}

void LubricationForce::check_bounds(const BlowUpGuard& guard, const ParticleSystem& particles) const {
  (void)particles;
  if (last_solve_.converged) return;
  std::ostringstream what;
  what << "the implicit squeeze's conjugate gradients did not converge: relative residual " << last_solve_.residual
       << " after " << last_solve_.iterations << " iterations, tolerance " << parameters_.squeeze_tolerance
       << "; lower integrator.timestep, or raise forces.lubrication.squeeze_tolerance";
  guard.fail(what.str());
}

std::vector<LubricatedPair> LubricationForce::pairs() const {
  std::vector<LubricatedPair> all;
  for_each_pair([&all](const LubricatedPair& pair) { all.push_back(pair); });
  return all;
}

void LubricationForce::add_stress(const ForceContext& context, const ParticleSystem& particles,
                                  StressParts& stress) const {
  (void)particles;
  Mat3 sum = Mat3::Zero();
  for_each_pair([&sum](const LubricatedPair& pair) { sum += pair.branch * pair.force_on_i.transpose(); });
  stress.lubrication += 0.5 * (sum + sum.transpose()) / context.box.volume();
}

void LubricationForce::describe_near_contacts(const ParticleSystem& particles,
                                              std::vector<ContactRecord>& near) const {
  for_each_normal_pair([&](const LubricatedPair& pair) {
    if (pair.touching) return;
    const double touching = particles.radius[pair.i] + particles.radius[pair.j];
    const double distance = pair.branch.norm();
    const double gap = distance - touching;
    if (!(gap < parameters_.gap_min * 0.5 * touching)) return;
    ContactRecord record;
    record.i = pair.i;
    record.j = pair.j;
    record.branch = pair.branch;
    record.overlap = -gap;
    record.normal_lubrication = -pair.force_on_i.dot(pair.branch / distance);
    near.push_back(record);
  });
}

void LubricationForce::annotate_contacts(std::vector<ContactRecord>& contacts) const {
  // The touching pairs sorted by (i, j), so the records may come in any order.
  std::vector<const LubricatedPair*> touching;
  for_each_normal_pair([&touching](const LubricatedPair& pair) {
    if (pair.touching) touching.push_back(&pair);
  });
  const auto key_of = [](const LubricatedPair* pair) { return std::make_tuple(pair->i, pair->j); };
  std::sort(touching.begin(), touching.end(),
            [&](const LubricatedPair* p, const LubricatedPair* q) { return key_of(p) < key_of(q); });
  for (ContactRecord& record : contacts) {
    const auto key = std::make_tuple(record.i, record.j);
    auto found = std::lower_bound(touching.begin(), touching.end(), key,
                                  [&](const LubricatedPair* pair, const auto& k) { return key_of(pair) < k; });
    if (found == touching.end() || key_of(*found) != key) continue;
    // A pair evaluated in two parts (multiple time steps) has a record in each: their sum.
    double normal = -(*found)->force_on_i.dot((*found)->branch.normalized());
    for (++found; found != touching.end() && key_of(*found) == key; ++found) {
      normal += -(*found)->force_on_i.dot((*found)->branch.normalized());
    }
    record.normal_lubrication = normal;
  }
}

}  // namespace thicket::physics
