#pragma once
#include <chrono>
#include <iosfwd>
#include <memory>

#include "thicket/framework/progress.hpp"

namespace thicket::app {

enum class ProgressStyle { bar, lines, none };

// A bar redrawn in place (terminal), a plain line every tenth of the run (a log file), or nothing.
[[nodiscard]] std::unique_ptr<ProgressReporter> make_progress(ProgressStyle style, std::ostream& stream,
                                                              double end_strain, std::size_t particles);

}  // namespace thicket::app
