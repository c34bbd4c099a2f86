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
  // Sizes the extra threads' arrays for `particles` particles, zeroed; a no-op when they
  // already are (add_into leaves them zeroed).
  void prepare(std::size_t particles);
  // Where thread `thread` adds its forces and torques.
  [[nodiscard]] Vec3* force(int thread, ParticleSystem& particles);
  [[nodiscard]] Vec3* torque(int thread, ParticleSystem& particles);
  // Adds the extra threads' sums into the particles' forces and torques, in thread order, and
  // zeroes them for the next evaluation (one pass over the arrays instead of two).
  void add_into(ParticleSystem& particles);

 private:
  int threads_;
  std::vector<std::vector<Vec3>> force_;   // threads 1..T-1
  std::vector<std::vector<Vec3>> torque_;
};

// One thread's own object, alone on its cache lines: per-thread vectors side by side would
// have the threads write the same line at every push_back (false sharing made two threads
// slower than one; docs/benchmarks.md).
template <class T>
struct alignas(64) ThreadLocal {
  T value;
};

// Below this many pairs a pair loop runs on one thread, and below this many particles a
// per-particle loop does: the fork and join (~1 us) cost more than they save.
inline constexpr std::size_t min_pairs_per_parallel_loop = 2048;
inline constexpr std::size_t min_particles_per_parallel_loop = 1024;

}  // namespace thicket::physics
