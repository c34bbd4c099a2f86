#pragma once
#include <span>
#include <string>
#include <vector>

#include "thicket/framework/clock.hpp"
#include "thicket/framework/sink.hpp"
#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/particle_system.hpp"
#include "thicket/physics/tangential_spring.hpp"

namespace thicket::physics {

// The configuration a run ends with, as docs/output-format.md lays out /final/:
//   id (N, int64), position, velocity, angular_velocity (N x 3, float64), diameter (N),
//   box_size (3); attributes shear_offset, strain, time (float64) and step (int64); and the
//   group contacts/ with the tangential springs: id_i, id_j (K, int64), stretch (K x 3).
void write_final_state(Sink& group, const ParticleSystem& particles, const LeesEdwardsBox& box, const Clock& clock,
                       std::span<const TangentialSpring> springs);

struct FinalState {
  std::vector<ParticleSeed> particles;
  Vec3 box_size = Vec3::Ones();
  double shear_offset = 0.0;
  std::vector<TangentialSpring> springs;  // /final/contacts; empty if the file has none
};

// Reads /final/ of a thicket output file; throws std::runtime_error saying what is missing.
[[nodiscard]] FinalState read_final_state(const std::string& path);

}  // namespace thicket::physics
