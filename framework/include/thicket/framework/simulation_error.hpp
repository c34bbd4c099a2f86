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

// A run that its scene asks to end before its length, with a sound state: what it would go on
// to measure is not what the scene asked for (e.g. the contact stiffness rule, told
// `off_target: stop`, ended the warm-up with k_n at its bound and the overlaps off their target).
// Not a blow-up: the file says `stopped: <why>`, never `complete`, and keeps /final/.
// The message says when, why, and what to change.
class RunStoppedByScene : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace thicket
