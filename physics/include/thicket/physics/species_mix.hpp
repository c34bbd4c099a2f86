#pragma once
#include <cstddef>
#include <span>
#include <vector>

namespace thicket::physics {

// The number fraction of each species, n_k / N, proportional to volume_ratio_k / d_k^3 (an
// empty volume_ratio means equal volumes); finite for any positive finite inputs, summing to 1.
[[nodiscard]] std::vector<double> species_number_fractions(std::span<const double> diameters,
                                                           std::span<const double> volume_ratio);

// How many spheres of each diameter make up N: n_k proportional to volume_ratio_k / d_k^3
// (species k takes volume share volume_ratio_k), rounded by largest remainder (ties to the
// smaller diameter) so that the counts sum to N, whatever the order of the species. An empty
// volume_ratio means equal volumes. 1872 spheres of [1, 1.4] at equal volumes are 1372 + 500
// (the paper's N_s/N_l = 1.4^3).
[[nodiscard]] std::vector<std::size_t> species_counts(std::size_t total, std::span<const double> diameters,
                                                      std::span<const double> volume_ratio);

// The side of the cube in which these spheres fill the volume fraction phi.
[[nodiscard]] double cubic_box_side(std::span<const std::size_t> counts, std::span<const double> diameters,
                                    double volume_fraction);

}  // namespace thicket::physics
