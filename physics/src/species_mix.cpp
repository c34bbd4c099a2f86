#include "thicket/physics/species_mix.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace thicket::physics {

std::vector<double> species_number_fractions(std::span<const double> diameters, std::span<const double> volume_ratio) {
  if (diameters.empty()) throw std::invalid_argument("species_number_fractions: no diameters");
  if (!volume_ratio.empty() && volume_ratio.size() != diameters.size()) {
    throw std::invalid_argument("species_number_fractions: volume_ratio and diameters differ in length");
  }
  const std::size_t k_count = diameters.size();
  // n_k ~ share_k / d_k^3, taken in logarithms and scaled by the largest: share / d^3 itself
  // overflows or underflows for ratios and diameters a scene can write (1e307, 1e-320), which
  // made the counts NaN or wrapped them round.
  std::vector<double> log_weight(k_count);
  for (std::size_t k = 0; k < k_count; ++k) {
    const double share = volume_ratio.empty() ? 1.0 : volume_ratio[k];
    if (!(diameters[k] > 0.0) || !(share > 0.0) || !std::isfinite(diameters[k]) || !std::isfinite(share)) {
      throw std::invalid_argument("species_number_fractions: diameters and volume ratios must be positive and finite");
    }
    log_weight[k] = std::log(share) - 3.0 * std::log(diameters[k]);
  }
  const double largest = *std::max_element(log_weight.begin(), log_weight.end());
  std::vector<double> fraction(k_count);
  for (std::size_t k = 0; k < k_count; ++k) fraction[k] = std::exp(log_weight[k] - largest);  // in (0, 1], one is 1
  const double sum = std::accumulate(fraction.begin(), fraction.end(), 0.0);
  for (double& f : fraction) f /= sum;
  return fraction;
}

std::vector<std::size_t> species_counts(std::size_t total, std::span<const double> diameters,
                                        std::span<const double> volume_ratio) {
  const std::vector<double> fraction = species_number_fractions(diameters, volume_ratio);
  const std::size_t k_count = fraction.size();
  std::vector<std::size_t> counts(k_count);
  std::vector<double> remainder(k_count);
  std::size_t assigned = 0;
  for (std::size_t k = 0; k < k_count; ++k) {
    const double ideal = std::min(static_cast<double>(total) * fraction[k], static_cast<double>(total));
    counts[k] = std::min(static_cast<std::size_t>(std::floor(ideal)), total - assigned);
    remainder[k] = ideal - std::floor(ideal);
    assigned += counts[k];
  }
  // Largest remainder (Hamilton's method); ties go to the smaller diameter, so that the counts
  // do not depend on the order the species are listed in.
  std::vector<std::size_t> order(k_count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (remainder[a] != remainder[b]) return remainder[a] > remainder[b];
    return diameters[a] < diameters[b];
  });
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
