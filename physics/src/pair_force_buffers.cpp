#include "thicket/physics/pair_force_buffers.hpp"

#include <algorithm>
#include <stdexcept>

namespace thicket::physics {

PairForceBuffers::PairForceBuffers(int threads) : threads_(threads) {
  if (threads < 1) throw std::invalid_argument("PairForceBuffers: at least one thread");
  force_.resize(static_cast<std::size_t>(threads - 1));
  torque_.resize(static_cast<std::size_t>(threads - 1));
}

void PairForceBuffers::prepare(std::size_t particles) {
  for (std::size_t t = 0; t < force_.size(); ++t) {
    if (force_[t].size() == particles) continue;
    force_[t].assign(particles, Vec3::Zero());
    torque_[t].assign(particles, Vec3::Zero());
  }
}

Vec3* PairForceBuffers::force(int thread, ParticleSystem& particles) {
  return thread == 0 ? particles.force.data() : force_[static_cast<std::size_t>(thread - 1)].data();
}

Vec3* PairForceBuffers::torque(int thread, ParticleSystem& particles) {
  return thread == 0 ? particles.torque.data() : torque_[static_cast<std::size_t>(thread - 1)].data();
}

void PairForceBuffers::add_into(ParticleSystem& particles) {
  const std::size_t n = particles.size();
  for (std::size_t t = 0; t < force_.size(); ++t) {
    if (force_[t].size() != n) throw std::logic_error("PairForceBuffers: prepared for another particle count");
    Vec3* force = force_[t].data();
    Vec3* torque = torque_[t].data();
#pragma omp parallel for num_threads(threads_) schedule(static) if (n >= min_particles_per_parallel_loop)
    for (std::size_t k = 0; k < n; ++k) {
      particles.force[k] += force[k];
      particles.torque[k] += torque[k];
      force[k] = Vec3::Zero();
      torque[k] = Vec3::Zero();
    }
  }
}

}  // namespace thicket::physics
