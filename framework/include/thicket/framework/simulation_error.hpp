#pragma once
#include <stdexcept>
#include <string>

namespace thicket {

// A run that cannot go on (NaN, an overlap beyond its bound, a particle jumping too far).
// The message names the step, strain, particle(s) and the parameter to change.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace thicket
