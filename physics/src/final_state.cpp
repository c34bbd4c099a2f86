#include "thicket/physics/final_state.hpp"

#include <stdexcept>

#include "thicket/framework/hdf5_output.hpp"

namespace thicket::physics {
namespace {

std::vector<double> flatten(const std::vector<Vec3>& vectors) {
  std::vector<double> flat;
  flat.reserve(3 * vectors.size());
  for (const Vec3& v : vectors) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
  return flat;
}

}  // namespace

void write_final_state(Sink& group, const ParticleSystem& particles, const LeesEdwardsBox& box, const Clock& clock) {
  const std::size_t n = particles.size();
  std::vector<std::int64_t> ids(particles.id.begin(), particles.id.end());
  std::vector<double> diameters(n);
  for (std::size_t k = 0; k < n; ++k) diameters[k] = 2.0 * particles.radius[k];
  group.write("id", ids, {n});
  group.write("position", flatten(particles.position), {n, 3});
  group.write("velocity", flatten(particles.velocity), {n, 3});
  group.write("angular_velocity", flatten(particles.angular_velocity), {n, 3});
  group.write("diameter", diameters, {n});
  const std::vector<double> size{box.size().x(), box.size().y(), box.size().z()};
  group.write("box_size", size, {3});
  group.set_attribute("shear_offset", box.offset());
  group.set_attribute("shear_rate", box.shear_rate());
  group.set_attribute("strain", clock.strain);
  group.set_attribute("time", clock.time);
  group.set_attribute("step", clock.step);
}

FinalState read_final_state(const std::string& path) {
  const Hdf5Input input(path);
  for (const char* name : {"id", "position", "diameter", "box_size"}) {
    if (!input.exists(std::string("/final/") + name)) {
      throw std::runtime_error(path + " has no /final/" + name + " (is it the output of a finished thicket run?)");
    }
  }
  const std::vector<std::int64_t> ids = input.read_integers("/final/id");
  const std::vector<Vec3> positions = input.read_vectors("/final/position");
  const std::vector<double> diameters = input.read_reals("/final/diameter");
  const std::size_t n = ids.size();
  const auto optional_vectors = [&](const std::string& name) {
    const std::string dataset = "/final/" + name;
    return input.exists(dataset) ? input.read_vectors(dataset) : std::vector<Vec3>(n, Vec3::Zero());
  };
  const std::vector<Vec3> velocities = optional_vectors("velocity");
  const std::vector<Vec3> angular = optional_vectors("angular_velocity");
  if (positions.size() != n || diameters.size() != n || velocities.size() != n || angular.size() != n) {
    throw std::runtime_error(path + ": the /final/ datasets disagree on the number of particles");
  }
  const std::vector<double> size = input.read_reals("/final/box_size");
  if (size.size() != 3) throw std::runtime_error(path + ": /final/box_size does not hold 3 values");

  FinalState state;
  state.box_size = Vec3(size[0], size[1], size[2]);
  // Written as an attribute; a 1-element dataset is accepted too.
  if (input.exists("/final/shear_offset")) {
    state.shear_offset = input.read_reals("/final/shear_offset").at(0);
  } else {
    state.shear_offset = input.attribute_real("/final", "shear_offset");
  }
  state.particles.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (ids[k] < 0) throw std::runtime_error(path + ": /final/id holds a negative id");
    state.particles[k] = {static_cast<std::uint64_t>(ids[k]), diameters[k], positions[k], velocities[k], angular[k]};
  }
  return state;
}

}  // namespace thicket::physics
