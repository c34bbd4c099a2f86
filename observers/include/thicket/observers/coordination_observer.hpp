#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "thicket/framework/observer.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

// Contact numbers (docs/observers.md, "coordination"): Z = 2 N_c / N with and without rattlers,
// Z split by contact state and by species pair, and the distribution of contacts per particle.
class CoordinationObserver final : public Observer {
 public:
  static ComponentInfo info();
  explicit CoordinationObserver(const Settings& params);

  // The near contacts too, for Z_within_gap_min.
  [[nodiscard]] Needs needs() const override { return Need::contacts | Need::near_contacts; }
  void begin_run(const RunInfo& run, Sink& sink) override;
  void observe(const SnapshotView& snapshot, Sink& sink) override;
  void end_run(Sink& sink, Summary& summary, const std::string& prefix) override;
  [[nodiscard]] bool resumable() const override { return true; }
  void write_checkpoint(Sink& state) const override;
  void read_checkpoint(const StateReader& state) override;

 private:
  std::int64_t rattler_threshold_;
  std::size_t max_contacts_;
  std::optional<std::size_t> species_count_;  // fixed by the first snapshot
  SeriesStatistics statistics_;
};

// Z without rattlers: the mean contact number over the particles left after repeatedly
// removing every particle with fewer than `threshold` contacts among the remaining ones.
// Returns {Z, number of non-rattlers}; Z is 0 when nothing remains.
struct BackboneCoordination {
  double z = 0.0;
  std::size_t particles = 0;
};
[[nodiscard]] BackboneCoordination coordination_without_rattlers(std::size_t particle_count,
                                                                 std::span<const ContactRecord> contacts,
                                                                 std::int64_t threshold);

// The fraction of particles with k contacts, k = 0 .. max_contacts; the last entry holds the
// particles with max_contacts or more. The entries sum to 1 (for particle_count > 0).
[[nodiscard]] std::vector<double> contact_number_fractions(std::size_t particle_count,
                                                           std::span<const ContactRecord> contacts,
                                                           std::size_t max_contacts);

// Z_state = 2 N_state / N for each ContactState (indexed by its value: frictionless, sticking,
// sliding); the three sum to Z = 2 N_c / N.
[[nodiscard]] std::array<double, 3> coordination_by_state(std::size_t particle_count,
                                                          std::span<const ContactRecord> contacts);

// Contacts by species pair: z_pair[a * species + b] = Z_ab, the number of contacts a particle of
// species a has with particles of species b, averaged over the particles of species a
// (Z_aa = 2 N_aa / N_a, Z_ab = N_ab / N_a for a != b), and z_species[a] = sum_b Z_ab, the mean
// contact number of species a. A species without particles has Z 0.
struct SpeciesCoordination {
  std::size_t species = 0;
  std::vector<double> z_pair;
  std::vector<double> z_species;
};
[[nodiscard]] SpeciesCoordination coordination_by_species(std::span<const std::uint8_t> species,
                                                          std::size_t species_count,
                                                          std::span<const ContactRecord> contacts);

}  // namespace thicket::observers
