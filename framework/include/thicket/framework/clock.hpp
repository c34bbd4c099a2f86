#pragma once
#include <cstdint>

namespace thicket {

// Where a run is: the step count, the simulated time and the accumulated shear strain.
struct Clock {
  std::int64_t step = 0;
  double time = 0.0;
  double strain = 0.0;
};

}  // namespace thicket
