#include "thicket/observers/coordination_observer.hpp"

#include <vector>

namespace thicket::observers {

ComponentInfo CoordinationObserver::info() {
  auto schema = std::make_shared<ParameterSchema>(
      "coordination", "Mean contact number Z = 2 N_c / N, with and without rattlers.");
  schema->add({.name = "rattler_threshold",
               .type = ParameterType::integer,
               .doc = "a particle with fewer contacts than this is a rattler (removed iteratively); "
                      "4 = d + 1 is the frictionless 3-D rigidity count",
               .default_value = "4",
               .bounds = {.min = 1}});
  return {"coordination", schema->doc(), schema};
}

CoordinationObserver::CoordinationObserver(const Settings& params)
    : rattler_threshold_(params.integer("rattler_threshold")) {}

BackboneCoordination coordination_without_rattlers(std::size_t particle_count,
                                                   std::span<const ContactRecord> contacts,
                                                   std::int64_t threshold) {
  std::vector<std::int64_t> degree(particle_count, 0);
  for (const ContactRecord& c : contacts) {
    ++degree[c.i];
    ++degree[c.j];
  }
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

void CoordinationObserver::observe(const SnapshotView& snapshot, Sink& sink) {
  const auto n = static_cast<double>(snapshot.particle_count());
  statistics_.record(sink, "contacts", static_cast<double>(snapshot.contacts.size()));
  statistics_.record(sink, "Z", 2.0 * static_cast<double>(snapshot.contacts.size()) / n);
  const BackboneCoordination backbone =
      coordination_without_rattlers(snapshot.particle_count(), snapshot.contacts, rattler_threshold_);
  statistics_.record(sink, "Z_without_rattlers", backbone.z);
  statistics_.record(sink, "rattler_fraction", 1.0 - static_cast<double>(backbone.particles) / n);
}

void CoordinationObserver::end_run(Sink& sink, Summary& summary, const std::string& prefix) {
  statistics_.write(sink, summary, prefix);
}

}  // namespace thicket::observers
