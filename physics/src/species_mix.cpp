#include "thicket/physics/species_mix.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace thicket::physics {

std::vector<std::size_t> species_counts(std::size_t total, std::span<const double> diameters,
                                        std::span<const double> volume_ratio) {
  if (diameters.empty()) throw std::invalid_argument("species_counts: no diameters");
  if (!volume_ratio.empty() && volume_ratio.size() != diameters.size()) {
    throw std::invalid_argument("species_counts: volume_ratio and diameters differ in length");
  }
  const std::size_t k_count = diameters.size();
  std::vector<double> weight(k_count);
  for (std::size_t k = 0; k < k_count; ++k) {
    const double share = volume_ratio.empty() ? 1.0 : volume_ratio[k];
    if (!(diameters[k] > 0.0) || !(share > 0.0)) {
      throw std::invalid_argument("species_counts: diameters and volume ratios must be positive");
    }
    weight[k] = share / (diameters[k] * diameters[k] * diameters[k]);
  }
  const double weight_sum = std::accumulate(weight.begin(), weight.end(), 0.0);
  std::vector<std::size_t> counts(k_count);
  std::vector<double> remainder(k_count);
  std::size_t assigned = 0;
  for (std::size_t k = 0; k < k_count; ++k) {
    const double ideal = static_cast<double>(total) * weight[k] / weight_sum;
    counts[k] = static_cast<std::size_t>(std::floor(ideal));
    remainder[k] = ideal - std::floor(ideal);
    assigned += counts[k];
  }
  // Largest remainder (Hamilton's method); ties go to the earlier species.
  std::vector<std::size_t> order(k_count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return remainder[a] > remainder[b]; });
  for (std::size_t r = 0; assigned < total; ++r, ++assigned) ++counts[order[r % k_count]];
  return counts;
}

double cubic_box_side(std::span<const std::size_t> counts, std::span<const double> diameters, double volume_fraction) {
  if (counts.size() != diameters.size()) throw std::invalid_argument("cubic_box_side: size mismatch");
  if (!(volume_fraction > 0.0)) throw std::invalid_argument("cubic_box_side: volume fraction must be positive");
  double solid = 0.0;
  for (std::size_t k = 0; k < counts.size(); ++k) {
    solid += static_cast<double>(counts[k]) * std::numbers::pi / 6.0 * diameters[k] * diameters[k] * diameters[k];
  }
  return std::cbrt(solid / volume_fraction);
}

}  // namespace thicket::physics
