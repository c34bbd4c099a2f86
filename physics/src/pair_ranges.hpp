#pragma once
// The pair loop over threads, for the pair terms' sources (needs OpenMP, a private dependency).
#include <cstddef>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "thicket/physics/force_term.hpp"
#include "thicket/physics/pair_force_buffers.hpp"
#include "thicket/physics/particle_system.hpp"

namespace thicket::physics {

// Calls kernel(thread, begin, end, force, torque) over contiguous ranges of context.pairs, one
// per thread, with the arrays that thread adds into. On one thread (no buffers, or few pairs)
// it is kernel(0, 0, P, particles.force, particles.torque).
template <class Kernel>
void for_pair_ranges(const ForceContext& context, ParticleSystem& particles, Kernel&& kernel) {
  const std::size_t pairs = context.pairs.size();
  const int threads = context.buffers ? context.buffers->threads() : 1;
  if (threads == 1 || pairs < min_pairs_per_parallel_loop) {
    kernel(0, std::size_t{0}, pairs, particles.force.data(), particles.torque.data());
    return;
  }
  PairForceBuffers& buffers = *context.buffers;
#pragma omp parallel num_threads(threads)
  {
#ifdef _OPENMP
    const int thread = omp_get_thread_num();
#else
    const int thread = 0;
#endif
    const std::size_t begin = pairs * static_cast<std::size_t>(thread) / static_cast<std::size_t>(threads);
    const std::size_t end = pairs * static_cast<std::size_t>(thread + 1) / static_cast<std::size_t>(threads);
    kernel(thread, begin, end, buffers.force(thread, particles), buffers.torque(thread, particles));
  }
}

}  // namespace thicket::physics
