#include "thicket/physics/final_state.hpp"

#include <stdexcept>

#include "thicket/framework/hdf5_output.hpp"
#include "thicket/framework/vector_datasets.hpp"

namespace thicket::physics {
namespace {

// /final/contacts, if present (a file from before friction has none: all springs relaxed).
std::vector<TangentialSpring> read_springs(const Hdf5Input& input, const std::string& path) {
  if (!input.exists("/final/contacts")) return {};
  for (const char* name : {"id_i", "id_j", "stretch"}) {
    if (!input.exists(std::string("/final/contacts/") + name)) {
      throw std::runtime_error(path + " has /final/contacts but no /final/contacts/" + name);
    }
  }
  const std::vector<std::int64_t> id_i = input.read_integers("/final/contacts/id_i");
  const std::vector<std::int64_t> id_j = input.read_integers("/final/contacts/id_j");
  const std::vector<Vec3> stretch = input.read_vectors("/final/contacts/stretch");
  if (id_j.size() != id_i.size() || stretch.size() != id_i.size()) {
    throw std::runtime_error(path + ": the /final/contacts datasets disagree on the number of springs");
  }
  std::vector<TangentialSpring> springs(id_i.size());
  for (std::size_t s = 0; s < springs.size(); ++s) {
    if (id_i[s] < 0 || id_j[s] < 0) throw std::runtime_error(path + ": /final/contacts holds a negative id");
    springs[s] = {static_cast<std::uint64_t>(id_i[s]), static_cast<std::uint64_t>(id_j[s]), stretch[s]};
  }
  return springs;
}

}  // namespace

void write_final_state(Sink& group, const ParticleSystem& particles, const LeesEdwardsBox& box, const Clock& clock,
                       std::span<const TangentialSpring> springs) {
  const std::size_t n = particles.size();
  std::vector<std::int64_t> ids(particles.id.begin(), particles.id.end());
  std::vector<double> diameters(n);
  for (std::size_t k = 0; k < n; ++k) diameters[k] = 2.0 * particles.radius[k];
  group.write("id", ids, {n});
  write_vectors(group, "position", particles.position);
  write_vectors(group, "velocity", particles.velocity);
  write_vectors(group, "angular_velocity", particles.angular_velocity);
  group.write("diameter", diameters, {n});
  const std::vector<double> size{box.size().x(), box.size().y(), box.size().z()};
  group.write("box_size", size, {3});
  group.set_attribute("shear_offset", box.offset());
  group.set_attribute("shear_rate", box.shear_rate());
  group.set_attribute("strain", clock.strain);
  group.set_attribute("time", clock.time);
  group.set_attribute("step", clock.step);

  // Written also when empty (a frictionless run), so the layout does not depend on the scene.
  const std::size_t k = springs.size();
  std::vector<std::int64_t> id_i(k);
  std::vector<std::int64_t> id_j(k);
  std::vector<double> stretch;
  stretch.reserve(3 * k);
  for (std::size_t s = 0; s < k; ++s) {
    id_i[s] = static_cast<std::int64_t>(springs[s].id_i);
    id_j[s] = static_cast<std::int64_t>(springs[s].id_j);
    stretch.insert(stretch.end(), {springs[s].stretch.x(), springs[s].stretch.y(), springs[s].stretch.z()});
  }
  Sink& contacts = group.group("contacts");
  contacts.write("id_i", id_i, {k});
  contacts.write("id_j", id_j, {k});
  contacts.write("stretch", stretch, {k, 3});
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
    const std::vector<double> offset = input.read_reals("/final/shear_offset");
    if (offset.size() != 1) throw std::runtime_error(path + ": /final/shear_offset does not hold 1 value");
    state.shear_offset = offset[0];
  } else {
    state.shear_offset = input.attribute_real("/final", "shear_offset");
  }
  state.particles.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (ids[k] < 0) throw std::runtime_error(path + ": /final/id holds a negative id");
    state.particles[k] = {static_cast<std::uint64_t>(ids[k]), diameters[k], positions[k], velocities[k], angular[k]};
  }
  state.springs = read_springs(input, path);
  return state;
}

}  // namespace thicket::physics
