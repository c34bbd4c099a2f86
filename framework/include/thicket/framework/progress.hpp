#pragma once
#include "thicket/framework/clock.hpp"

namespace thicket {

// How far a run is, for a progress bar or periodic lines. `fraction` is in [0, 1].
class ProgressReporter {
 public:
  virtual ~ProgressReporter() = default;
  virtual void update(const Clock& clock, double fraction) = 0;
  virtual void finish(const Clock& clock) = 0;
};

}  // namespace thicket
