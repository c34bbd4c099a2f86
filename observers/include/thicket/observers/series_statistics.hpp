#pragma once
#include <map>
#include <string>

#include "thicket/framework/accumulators.hpp"
#include "thicket/framework/sink.hpp"
#include "thicket/framework/summary.hpp"

namespace thicket::observers {

// Named scalar series of one observer: each value is appended to the sink as a time series and
// accumulated for the steady-state mean; at the end each mean goes to the summary as
// `<prefix>.<name>: {mean, stderr}` and to the sink as attributes `<name>.mean`, `<name>.stderr`.
class SeriesStatistics {
 public:
  void record(Sink& sink, const std::string& name, double value);
  void write(Sink& sink, Summary& summary, const std::string& prefix) const;

 private:
  std::map<std::string, BlockedMean> means_;
};

}  // namespace thicket::observers
