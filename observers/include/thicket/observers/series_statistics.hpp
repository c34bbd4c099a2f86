#pragma once
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "thicket/framework/accumulators.hpp"
#include "thicket/framework/sink.hpp"
#include "thicket/framework/state_reader.hpp"
#include "thicket/framework/summary.hpp"

namespace thicket::observers {

// Named series of one observer: each value is appended to the sink as a time series and
// accumulated for the steady-state mean (BlockedMean: mean with a blocked standard error).
//
// At the end (`write`):
// - a scalar series `<name>` goes to the summary as `<prefix>.<name>: {mean, stderr}` and to
//   the sink as attributes `<name>.mean`, `<name>.stderr`;
// - a row series `<name>` (one fixed-width row per observation) goes to the sink as the 1-D
//   datasets `<name>_mean` and `<name>_stderr` (one entry per column), and, if its columns were
//   named, to the summary as `<prefix>.<name>.<column>: {mean, stderr}`.
class SeriesStatistics {
 public:
  void record(Sink& sink, const std::string& name, double value);
  // `column_names` is empty or has one name per entry of `row`; the first call fixes the width.
  void record_row(Sink& sink, const std::string& name, std::span<const double> row,
                  std::span<const std::string_view> column_names = {});
  void write(Sink& sink, Summary& summary, const std::string& prefix) const;
  // Checkpoints: every value recorded so far (the means and their errors follow from them).
  void write_checkpoint(Sink& state) const;
  void read_checkpoint(const StateReader& state);

 private:
  struct RowSeries {
    std::vector<BlockedMean> columns;
    std::vector<std::string> column_names;
  };
  std::map<std::string, BlockedMean> means_;
  std::map<std::string, RowSeries> rows_;
};

}  // namespace thicket::observers
