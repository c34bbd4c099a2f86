#include "thicket/observers/undefined_value.hpp"

#include <cmath>
#include <limits>

namespace thicket::observers {

void record_if_defined(SeriesStatistics& statistics, Sink& sink, const std::string& name, double value) {
  if (std::isfinite(value)) {
    statistics.record(sink, name, value);
  } else {
    sink.append(name, std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace thicket::observers
