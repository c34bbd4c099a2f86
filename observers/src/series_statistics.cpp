#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

void SeriesStatistics::record(Sink& sink, const std::string& name, double value) {
  sink.append(name, value);
  means_[name].add(value);
}

void SeriesStatistics::write(Sink& sink, Summary& summary, const std::string& prefix) const {
  for (const auto& [name, accumulator] : means_) {
    const double mean = accumulator.mean();
    const double error = accumulator.standard_error();
    sink.set_attribute(name + ".mean", mean);
    sink.set_attribute(name + ".stderr", error);
    summary.set(prefix + "." + name, Summary::Mean{mean, error, accumulator.count()});
  }
}

}  // namespace thicket::observers
