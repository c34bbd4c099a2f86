#pragma once
#include <string>

#include "thicket/framework/sink.hpp"
#include "thicket/observers/series_statistics.hpp"

namespace thicket::observers {

// Appends a per-snapshot value that may be undefined in some snapshots (a mean over no
// contacts). A finite value is recorded and enters the steady mean; a non-finite one is written
// as NaN, so the series stays aligned with the scheduler's strain/step/time, and is left out of
// the mean.
void record_if_defined(SeriesStatistics& statistics, Sink& sink, const std::string& name, double value);

}  // namespace thicket::observers
