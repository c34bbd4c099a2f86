#include "thicket/framework/accumulators.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace thicket {

void BlockedMean::add(double value) { values_.push_back(value); }

double BlockedMean::mean() const {
  if (values_.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(values_.begin(), values_.end(), 0.0) / static_cast<double>(values_.size());
}

double BlockedMean::standard_error() const {
  if (values_.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> blocks = values_;
  const double m = mean();
  struct Level {
    double error;
    double uncertainty;
  };
  std::vector<Level> levels;
  // Flyvbjerg & Petersen (1989), Eqs. 27-28: for n blocks with variance c0,
  // error = sqrt(c0 / (n - 1)), and the error of that estimate is error / sqrt(2 (n - 1)).
  while (blocks.size() >= 2) {
    const auto n = static_cast<double>(blocks.size());
    double c0 = 0.0;
    for (double b : blocks) c0 += (b - m) * (b - m);
    c0 /= n;
    const double error = std::sqrt(c0 / (n - 1.0));
    levels.push_back({error, error / std::sqrt(2.0 * (n - 1.0))});
    if (blocks.size() < 8) break;  // the next level would have < 4 blocks
    std::vector<double> halved(blocks.size() / 2);
    for (std::size_t k = 0; k < halved.size(); ++k) halved[k] = 0.5 * (blocks[2 * k] + blocks[2 * k + 1]);
    blocks = std::move(halved);
  }
  // The plateau: the first level from which the estimate no longer grows beyond its own
  // uncertainty. Without a plateau (too short a series), the last level is the best bound.
  for (std::size_t k = 0; k + 1 < levels.size(); ++k) {
    if (levels[k + 1].error - levels[k].error <= levels[k].uncertainty) return levels[k].error;
  }
  return levels.back().error;
}

Histogram::Histogram(std::vector<double> edges, bool log)
    : edges_(std::move(edges)), counts_(edges_.size() - 1, 0.0), log_(log) {}

Histogram Histogram::linear(double lo, double hi, std::size_t bins) {
  if (!(hi > lo) || bins == 0) throw std::invalid_argument("Histogram::linear needs hi > lo and bins >= 1");
  std::vector<double> edges(bins + 1);
  for (std::size_t k = 0; k <= bins; ++k) edges[k] = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(bins);
  return Histogram(std::move(edges), false);
}

Histogram Histogram::logarithmic(double lo, double hi, std::size_t bins) {
  if (!(lo > 0.0) || !(hi > lo) || bins == 0) {
    throw std::invalid_argument("Histogram::logarithmic needs 0 < lo < hi and bins >= 1");
  }
  std::vector<double> edges(bins + 1);
  const double ratio = std::log(hi / lo);
  for (std::size_t k = 0; k <= bins; ++k) edges[k] = lo * std::exp(ratio * static_cast<double>(k) / static_cast<double>(bins));
  return Histogram(std::move(edges), true);
}

void Histogram::add(double value, double weight) {
  if (value < edges_.front()) {
    underflow_ += weight;
    return;
  }
  if (value >= edges_.back()) {
    overflow_ += weight;
    return;
  }
  const double lo = edges_.front();
  const double hi = edges_.back();
  const auto bins = static_cast<double>(counts_.size());
  double position = log_ ? std::log(value / lo) / std::log(hi / lo) * bins : (value - lo) / (hi - lo) * bins;
  auto k = static_cast<std::size_t>(position);
  if (k >= counts_.size()) k = counts_.size() - 1;
  // Floating-point edges: make sure the value really lies in [edge_k, edge_k+1).
  while (k > 0 && value < edges_[k]) --k;
  while (k + 1 < counts_.size() && value >= edges_[k + 1]) ++k;
  counts_[k] += weight;
}

void Histogram::clear() {
  std::fill(counts_.begin(), counts_.end(), 0.0);
  underflow_ = overflow_ = 0.0;
}

double Histogram::total() const {
  return std::accumulate(counts_.begin(), counts_.end(), 0.0) + underflow_ + overflow_;
}

std::vector<double> Histogram::density() const {
  std::vector<double> d(counts_.size(), 0.0);
  const double t = total();
  if (t <= 0.0) return d;
  for (std::size_t k = 0; k < counts_.size(); ++k) d[k] = counts_[k] / (t * (edges_[k + 1] - edges_[k]));
  return d;
}

void BlockedMean::write_checkpoint(Sink& state, std::string_view name) const {
  state.write(name, std::span<const double>(values_), {values_.size()});
}

void BlockedMean::read_checkpoint(const StateReader& state, const std::string& name) { values_ = state.reals(name); }

void Histogram::write_checkpoint(Sink& state) const {
  state.write("counts", std::span<const double>(counts_), {counts_.size()});
  write_value(state, "underflow", underflow_);
  write_value(state, "overflow", overflow_);
}

void Histogram::read_checkpoint(const StateReader& state) {
  std::vector<double> counts = state.reals("counts");
  if (counts.size() != counts_.size()) {
    throw std::runtime_error(state.path() + ": the checkpoint's histogram has " + std::to_string(counts.size()) +
                             " bins, the scene's " + std::to_string(counts_.size()));
  }
  counts_ = std::move(counts);
  underflow_ = state.real("underflow");
  overflow_ = state.real("overflow");
}

}  // namespace thicket
