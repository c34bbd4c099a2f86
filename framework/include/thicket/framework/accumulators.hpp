#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "thicket/framework/sink.hpp"
#include "thicket/framework/state_reader.hpp"

namespace thicket {

// The mean of a correlated time series with its standard error from blocking
// (Flyvbjerg & Petersen, J. Chem. Phys. 91, 461 (1989)): the series is repeatedly halved by
// averaging neighbour pairs; the error estimate grows while blocks are still correlated and
// plateaus once they are independent. We take the first blocking level whose estimate agrees
// with the next within its own uncertainty, or the largest level with >= 4 blocks.
class BlockedMean {
 public:
  void add(double value);
  [[nodiscard]] std::int64_t count() const { return static_cast<std::int64_t>(values_.size()); }
  [[nodiscard]] double mean() const;
  // NaN with fewer than 2 samples.
  [[nodiscard]] double standard_error() const;
  [[nodiscard]] const std::vector<double>& values() const { return values_; }
  // A checkpoint's dataset `name`: the values so far (the mean and its error follow from them).
  void write_checkpoint(Sink& state, std::string_view name) const;
  void read_checkpoint(const StateReader& state, const std::string& name);

 private:
  std::vector<double> values_;
};

// A histogram with fixed linear or logarithmic bins; values outside the range are counted
// apart (underflow / overflow) so the density of in-range bins stays honest.
class Histogram {
 public:
  static Histogram linear(double lo, double hi, std::size_t bins);
  static Histogram logarithmic(double lo, double hi, std::size_t bins);  // lo > 0

  void add(double value, double weight = 1.0);
  void clear();
  [[nodiscard]] const std::vector<double>& edges() const { return edges_; }
  [[nodiscard]] const std::vector<double>& counts() const { return counts_; }
  [[nodiscard]] double total() const;  // including under/overflow
  [[nodiscard]] double underflow() const { return underflow_; }
  [[nodiscard]] double overflow() const { return overflow_; }
  // counts / (total * bin width): integrates to the in-range fraction.
  [[nodiscard]] std::vector<double> density() const;
  // A checkpoint's group: the counts and the under/overflow (the bins are the scene's).
  void write_checkpoint(Sink& state) const;
  void read_checkpoint(const StateReader& state);

 private:
  Histogram(std::vector<double> edges, bool log);
  std::vector<double> edges_;
  std::vector<double> counts_;
  double underflow_ = 0.0;
  double overflow_ = 0.0;
  bool log_ = false;
};

}  // namespace thicket
