#include "thicket/observers/coordination_observer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace thicket::observers {

ComponentInfo CoordinationObserver::info() {
  auto schema = std::make_shared<ParameterSchema>(
      "coordination",
      "Mean contact number Z = 2 N_c / N, with and without rattlers, split by contact state and by species "
      "pair, and the distribution of contacts per particle; Z_within_gap_min counts the pairs closer than the "
      "lubrication's h_min too.");
  schema->add(declare("rattler_threshold", ParameterType::integer,
                      "a particle with fewer contacts than this is a rattler (removed iteratively); "
                      "4 = d + 1 is the frictionless 3-D rigidity count")
                  .defaults_to("4")
                  .at_least(1.0));
  schema->add(declare("max_contacts", ParameterType::integer,
                      "K: contact_number_fraction has bins k = 0 .. K, the last one holding the particles with "
                      ">= K contacts")
                  .defaults_to("16")
                  .at_least(1.0));
  return {"coordination", schema->doc(), schema};
}

CoordinationObserver::CoordinationObserver(const Settings& params)
    : rattler_threshold_(params.integer("rattler_threshold")),
      max_contacts_(static_cast<std::size_t>(params.integer("max_contacts"))) {}

namespace {

std::vector<std::int64_t> contacts_per_particle(std::size_t particle_count, std::span<const ContactRecord> contacts) {
  std::vector<std::int64_t> degree(particle_count, 0);
  for (const ContactRecord& c : contacts) {
    ++degree[c.i];
    ++degree[c.j];
  }
  return degree;
}

}  // namespace

BackboneCoordination coordination_without_rattlers(std::size_t particle_count,
                                                   std::span<const ContactRecord> contacts,
                                                   std::int64_t threshold) {
  std::vector<std::int64_t> degree = contacts_per_particle(particle_count, contacts);
  std::vector<bool> removed(particle_count, false);
  std::vector<std::vector<std::uint32_t>> neighbours(particle_count);
  for (const ContactRecord& c : contacts) {
    neighbours[c.i].push_back(c.j);
    neighbours[c.j].push_back(c.i);
  }
  // Peel rattlers: removing one lowers its neighbours' counts, which may make them rattlers.
  std::vector<std::uint32_t> queue;
  for (std::uint32_t p = 0; p < particle_count; ++p) {
    if (degree[p] < threshold) {
      removed[p] = true;
      queue.push_back(p);
    }
  }
  while (!queue.empty()) {
    const std::uint32_t p = queue.back();
    queue.pop_back();
    for (std::uint32_t q : neighbours[p]) {
      if (removed[q]) continue;
      if (--degree[q] < threshold) {
        removed[q] = true;
        queue.push_back(q);
      }
    }
  }
  BackboneCoordination result;
  std::int64_t contact_ends = 0;
  for (std::size_t p = 0; p < particle_count; ++p) {
    if (!removed[p]) {
      ++result.particles;
      contact_ends += degree[p];
    }
  }
  if (result.particles > 0) result.z = static_cast<double>(contact_ends) / static_cast<double>(result.particles);
  return result;
}

std::vector<double> contact_number_fractions(std::size_t particle_count, std::span<const ContactRecord> contacts,
                                             std::size_t max_contacts) {
  std::vector<double> fractions(max_contacts + 1, 0.0);
  if (particle_count == 0) return fractions;
  // Count first, divide once: each fraction is then the correctly rounded count / N.
  for (std::int64_t k : contacts_per_particle(particle_count, contacts)) {
    fractions[std::min(static_cast<std::size_t>(k), max_contacts)] += 1.0;
  }
  for (double& f : fractions) f /= static_cast<double>(particle_count);
  return fractions;
}

std::array<double, 3> coordination_by_state(std::size_t particle_count, std::span<const ContactRecord> contacts) {
  std::array<double, 3> z{};
  if (particle_count == 0) return z;
  for (const ContactRecord& c : contacts) z[static_cast<std::size_t>(c.state)] += 1.0;
  for (double& value : z) value *= 2.0 / static_cast<double>(particle_count);
  return z;
}

SpeciesCoordination coordination_by_species(std::span<const std::uint8_t> species, std::size_t species_count,
                                            std::span<const ContactRecord> contacts) {
  SpeciesCoordination result;
  result.species = species_count;
  result.z_pair.assign(species_count * species_count, 0.0);
  result.z_species.assign(species_count, 0.0);
  std::vector<double> members(species_count, 0.0);
  for (std::uint8_t s : species) members[s] += 1.0;
  // Each contact has two ends: one on i (partner j) and one on j (partner i).
  for (const ContactRecord& c : contacts) {
    const std::size_t a = species[c.i];
    const std::size_t b = species[c.j];
    result.z_pair[a * species_count + b] += 1.0;
    result.z_pair[b * species_count + a] += 1.0;
  }
  for (std::size_t a = 0; a < species_count; ++a) {
    if (members[a] == 0.0) continue;
    for (std::size_t b = 0; b < species_count; ++b) {
      result.z_pair[a * species_count + b] /= members[a];
      result.z_species[a] += result.z_pair[a * species_count + b];
    }
  }
  return result;
}

void CoordinationObserver::begin_run(const RunInfo& run, Sink& sink) {
  (void)run;
  std::vector<std::int64_t> bins(max_contacts_ + 1);
  for (std::size_t k = 0; k < bins.size(); ++k) bins[k] = static_cast<std::int64_t>(k);
  sink.write("contact_number", bins, {bins.size()});
  sink.write_text("contact_number_bins",
                  "contact_number_fraction[:, k] = fraction of particles with k contacts, k = 0 .. " +
                      std::to_string(max_contacts_) + "; the last column holds those with >= " +
                      std::to_string(max_contacts_));
}

void CoordinationObserver::observe(const SnapshotView& snapshot, Sink& sink) {
  const std::size_t particle_count = snapshot.particle_count();
  const auto n = static_cast<double>(particle_count);
  const std::span<const ContactRecord> contacts = snapshot.contacts();
  statistics_.record(sink, "contacts", static_cast<double>(contacts.size()));
  statistics_.record(sink, "Z", 2.0 * static_cast<double>(contacts.size()) / n);
  // The pairs "at contact" as the regularised lubrication sees them: touching, or closer than
  // h_min (xi < xi_min in the paper's terms), where the lubrication no longer grows.
  statistics_.record(sink, "Z_within_gap_min",
                     2.0 * static_cast<double>(contacts.size() + snapshot.near_contacts().size()) / n);
  const BackboneCoordination backbone =
      coordination_without_rattlers(particle_count, contacts, rattler_threshold_);
  statistics_.record(sink, "Z_without_rattlers", backbone.z);
  statistics_.record(sink, "rattler_fraction", 1.0 - static_cast<double>(backbone.particles) / n);

  const std::array<double, 3> by_state = coordination_by_state(particle_count, contacts);
  statistics_.record(sink, "Z_frictionless", by_state[static_cast<std::size_t>(ContactState::frictionless)]);
  statistics_.record(sink, "Z_sticking", by_state[static_cast<std::size_t>(ContactState::sticking)]);
  statistics_.record(sink, "Z_sliding", by_state[static_cast<std::size_t>(ContactState::sliding)]);

  const std::span<const std::uint8_t> species = snapshot.species();
  const std::size_t present =
      species.empty() ? 1 : static_cast<std::size_t>(*std::max_element(species.begin(), species.end())) + 1;
  if (!species_count_) species_count_ = present;
  if (*species_count_ != present) {
    // The series Z_s<a>_s<b> are fixed by the first snapshot; a run cannot change its species.
    throw std::logic_error("coordination: the snapshot has " + std::to_string(present) + " species, the first had " +
                           std::to_string(*species_count_));
  }
  const SpeciesCoordination by_species = coordination_by_species(species, present, contacts);
  for (std::size_t a = 0; a < present; ++a) {
    const std::string name_a = "Z_s" + std::to_string(a);
    statistics_.record(sink, name_a, by_species.z_species[a]);
    for (std::size_t b = 0; b < present; ++b) {
      statistics_.record(sink, name_a + "_s" + std::to_string(b), by_species.z_pair[a * present + b]);
    }
  }

  statistics_.record_row(sink, "contact_number_fraction",
                         contact_number_fractions(particle_count, contacts, max_contacts_));
}

void CoordinationObserver::end_run(Sink& sink, Summary& summary, const std::string& prefix) {
  statistics_.write(sink, summary, prefix);
}

void CoordinationObserver::write_checkpoint(Sink& state) const {
  write_value(state, "species_count", species_count_ ? static_cast<std::int64_t>(*species_count_) : std::int64_t{-1});
  statistics_.write_checkpoint(state.group("statistics"));
}

void CoordinationObserver::read_checkpoint(const StateReader& state) {
  const std::int64_t species = state.integer("species_count");
  species_count_ = species < 0 ? std::nullopt : std::optional<std::size_t>(static_cast<std::size_t>(species));
  statistics_.read_checkpoint(state.group("statistics"));
}

}  // namespace thicket::observers
