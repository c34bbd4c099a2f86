#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "thicket/framework/sink.hpp"
#include "thicket/framework/state_reader.hpp"

namespace thicket::observers {

// Bin-by-bin statistics of one histogram density per snapshot: the mean over snapshots and the
// sample standard deviation over snapshots (ddof = 1, numpy's np.std(..., ddof=1)), the spread
// the paper draws as error bars on P(theta). Streaming (Welford, Technometrics 4, 419 (1962)),
// so memory stays O(bins) however long the run, and numerically stable for nearly equal rows.
class DensityEnsemble {
 public:
  // The first density fixes the width; a later one of another width is a logic error.
  void add(std::span<const double> density);
  [[nodiscard]] std::int64_t count() const { return count_; }
  [[nodiscard]] const std::vector<double>& mean() const { return mean_; }
  // NaN in every bin with fewer than 2 snapshots (one snapshot says nothing about the spread).
  [[nodiscard]] std::vector<double> standard_deviation() const;
  // Checkpoints: the count, the running mean and M2.
  void write_checkpoint(Sink& state) const;
  void read_checkpoint(const StateReader& state);

 private:
  std::int64_t count_ = 0;
  std::vector<double> mean_;
  std::vector<double> squared_deviations_;  // Welford's M2: sum of squared deviations from the mean
};

}  // namespace thicket::observers
