#pragma once
#include "thicket/framework/stop_request.hpp"

namespace thicket::app {

// While in scope, SIGINT, SIGTERM and SIGHUP ask `request` to stop the run (which then finishes
// its chunk, writes its checkpoint and says `interrupted` in its file) instead of killing the
// process; a second such signal kills it as before. The previous dispositions come back at the
// end of the scope. Only one scope may be active at a time.
class StopOnSignals {
 public:
  explicit StopOnSignals(StopRequest& request);
  ~StopOnSignals();
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;
};

// Where the environment names a parent (THICKET_STOP_WITH_PARENT=<pid>, set by `thicket sweep`
// for its points), the kernel sends this process SIGTERM when that parent dies, so a killed
// sweep leaves no run behind it; a parent already gone stops the run at once.
void stop_with_parent(StopRequest& request);

// The environment variable stop_with_parent reads.
inline constexpr const char* stop_with_parent_variable = "THICKET_STOP_WITH_PARENT";

}  // namespace thicket::app
