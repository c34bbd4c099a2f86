#pragma once
#include <cstddef>
#include <span>
#include <vector>

#include "thicket/framework/linear_algebra.hpp"
#include "thicket/physics/force_term.hpp"
#include "thicket/physics/particle_system.hpp"

namespace thicket::physics {

// Per-thread accumulators for pair forces computed on several threads: a pair (i, j) adds to
// both particles, and two threads may share a particle, so each thread past the first adds
// into its own arrays, and the module sums them into the particles after every pair term, in
// thread order. Thread 0 adds into the particles directly. The pairs are split into the same
// contiguous ranges at every step, so a run is bitwise reproducible for a fixed thread count.
class PairForceBuffers {
 public:
  explicit PairForceBuffers(int threads);

  [[nodiscard]] int threads() const { return threads_; }
  // Zeroes the extra threads' arrays for `particles` particles (allocates only when N grows).
  void clear(std::size_t particles);
  // Where thread `thread` adds its forces and torques.
  [[nodiscard]] Vec3* force(int thread, ParticleSystem& particles);
  [[nodiscard]] Vec3* torque(int thread, ParticleSystem& particles);
  // Adds the extra threads' sums into the particles' forces and torques.
  void add_into(ParticleSystem& particles) const;

 private:
  int threads_;
  std::vector<std::vector<Vec3>> force_;   // threads 1..T-1
  std::vector<std::vector<Vec3>> torque_;
};

// Below this many pairs (or particles) a loop runs on one thread: the fork costs more than
// it saves.
inline constexpr std::size_t min_pairs_per_parallel_loop = 2048;

}  // namespace thicket::physics
