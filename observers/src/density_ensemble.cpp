#include "thicket/observers/density_ensemble.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace thicket::observers {

void DensityEnsemble::add(std::span<const double> density) {
  if (count_ == 0) {
    mean_.assign(density.size(), 0.0);
    squared_deviations_.assign(density.size(), 0.0);
  } else if (density.size() != mean_.size()) {
    throw std::logic_error("DensityEnsemble: densities of different widths");
  }
  ++count_;
  const auto n = static_cast<double>(count_);
  for (std::size_t k = 0; k < density.size(); ++k) {
    const double before = density[k] - mean_[k];
    mean_[k] += before / n;
    squared_deviations_[k] += before * (density[k] - mean_[k]);
  }
}

std::vector<double> DensityEnsemble::standard_deviation() const {
  std::vector<double> deviation(mean_.size(), std::numeric_limits<double>::quiet_NaN());
  if (count_ < 2) return deviation;
  const auto degrees_of_freedom = static_cast<double>(count_ - 1);
  for (std::size_t k = 0; k < deviation.size(); ++k) deviation[k] = std::sqrt(squared_deviations_[k] / degrees_of_freedom);
  return deviation;
}

void DensityEnsemble::write_checkpoint(Sink& state) const {
  write_value(state, "count", count_);
  state.write("mean", std::span<const double>(mean_), {mean_.size()});
  state.write("squared_deviations", std::span<const double>(squared_deviations_), {squared_deviations_.size()});
}

void DensityEnsemble::read_checkpoint(const StateReader& state) {
  count_ = state.integer("count");
  mean_ = state.reals("mean");
  squared_deviations_ = state.reals("squared_deviations");
}

}  // namespace thicket::observers
