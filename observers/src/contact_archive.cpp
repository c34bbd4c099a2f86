#include "thicket/observers/contact_archive.hpp"

#include <cmath>
#include <stdexcept>

#include "thicket/framework/vector_datasets.hpp"

namespace thicket::observers {
void ContactArchiveWriter::write(const SnapshotView& snapshot, Sink& group) {
  const std::size_t n = snapshot.particle_count();
  if (kept_ == 0) {
    Sink& grains = group.group("grains");
    std::vector<std::int64_t> ids(snapshot.ids().begin(), snapshot.ids().end());
    grains.write("id", ids, {n});
    grains.write("radius", std::vector<double>(snapshot.radii().begin(), snapshot.radii().end()), {n});
    std::vector<std::int64_t> species(snapshot.species().begin(), snapshot.species().end());
    grains.write("species", species, {n});
  }
  Sink& out = group.group("snapshot_" + std::to_string(kept_));
  out.set_attribute("strain", snapshot.clock.strain);
  out.set_attribute("step", static_cast<std::int64_t>(snapshot.clock.step));
  out.set_attribute("time", snapshot.clock.time);
  out.set_attribute("shear_offset", snapshot.box.shear_offset);
  out.set_attribute("shear_rate", snapshot.box.shear_rate);
  out.write("box_size", std::vector<double>{snapshot.box.size.x(), snapshot.box.size.y(), snapshot.box.size.z()}, {3});
  write_vectors(out, "position", snapshot.positions());

  const std::span<const ContactRecord> contacts = snapshot.contacts();
  const std::size_t k = contacts.size();
  std::vector<std::int64_t> i(k), j(k), state(k), image(3 * k);
  std::vector<double> normal_contact(k), normal_lubrication(k), tangential(3 * k), branch(3 * k);
  for (std::size_t c = 0; c < k; ++c) {
    const ContactRecord& record = contacts[c];
    i[c] = record.i;
    j[c] = record.j;
    state[c] = static_cast<std::int64_t>(record.state);
    normal_contact[c] = record.normal_contact;
    normal_lubrication[c] = record.normal_lubrication;
    for (int d = 0; d < 3; ++d) {
      const auto at = 3 * c + static_cast<std::size_t>(d);
      tangential[at] = record.tangential[d];
      branch[at] = record.branch[d];
      image[at] = record.image[static_cast<std::size_t>(d)];
    }
  }
  out.write("i", i, {k});
  out.write("j", j, {k});
  out.write("state", state, {k});
  out.write("normal_contact", normal_contact, {k});
  out.write("normal_lubrication", normal_lubrication, {k});
  out.write("tangential", tangential, {k, 3});
  out.write("branch", branch, {k, 3});
  out.write("image", image, {k, 3});
  ++kept_;
  group.set_attribute("snapshots_kept", kept_);
}

std::int64_t ArchivedSnapshot::count(const Hdf5Input& file, const std::string& group) {
  // Counted from the groups present rather than the attribute, which a killed run may not
  // have updated for its last snapshot.
  std::int64_t k = 0;
  while (file.exists(group + "/snapshot_" + std::to_string(k) + "/image")) ++k;
  return k;
}

ArchivedSnapshot ArchivedSnapshot::read(const Hdf5Input& file, const std::string& group, std::int64_t index) {
  const std::int64_t kept = count(file, group);
  if (kept == 0) {
    throw std::runtime_error("no stored contact snapshots in " + group +
                             " (run a force_network observer with keep_contacts: true)");
  }
  if (index < 0) index = kept - 1;
  if (index >= kept) {
    throw std::runtime_error("snapshot " + std::to_string(index) + " not stored: " + group + " holds snapshots 0.." +
                             std::to_string(kept - 1));
  }
  ArchivedSnapshot s;
  s.index_ = index;
  for (std::int64_t id : file.read_integers(group + "/grains/id")) s.ids_.push_back(static_cast<std::uint64_t>(id));
  s.radii_ = file.read_reals(group + "/grains/radius");
  for (std::int64_t sp : file.read_integers(group + "/grains/species")) s.species_.push_back(static_cast<std::uint8_t>(sp));
  // The contacts index the grains' radii (the overlap below) and species (the analyses).
  if (s.radii_.size() != s.ids_.size() || s.species_.size() != s.ids_.size()) {
    throw std::runtime_error(group + "/grains: id, radius and species differ in length");
  }
  const std::string at = group + "/snapshot_" + std::to_string(index);
  s.clock_.strain = file.attribute_real(at, "strain");
  // Stored as a real; a step that is not a whole int64 is a damaged file, not a number to cast.
  const double step = file.attribute_real(at, "step");
  if (!(std::trunc(step) == step && step >= 0.0 && step < 9223372036854775808.0)) {
    throw std::runtime_error(at + ": attribute step " + std::to_string(step) + " is not a step count");
  }
  s.clock_.step = static_cast<std::int64_t>(step);
  s.clock_.time = file.attribute_real(at, "time");
  s.box_.shear_offset = file.attribute_real(at, "shear_offset");
  s.box_.shear_rate = file.attribute_real(at, "shear_rate");
  const std::vector<double> box = file.read_reals(at + "/box_size");
  if (box.size() != 3) throw std::runtime_error(at + "/box_size does not hold 3 values");
  s.box_.size = Vec3(box[0], box[1], box[2]);
  s.positions_ = file.read_vectors(at + "/position");
  if (s.positions_.size() != s.ids_.size()) throw std::runtime_error(at + ": position and grains differ in length");

  const auto i = file.read_integers(at + "/i");
  const auto j = file.read_integers(at + "/j");
  const auto state = file.read_integers(at + "/state");
  const auto normal_contact = file.read_reals(at + "/normal_contact");
  const auto normal_lubrication = file.read_reals(at + "/normal_lubrication");
  const auto tangential = file.read_vectors(at + "/tangential");
  const auto branch = file.read_vectors(at + "/branch");
  const auto image = file.read_integers(at + "/image");
  const std::size_t k = i.size();
  if (j.size() != k || state.size() != k || normal_contact.size() != k || normal_lubrication.size() != k ||
      tangential.size() != k || branch.size() != k || image.size() != 3 * k) {
    throw std::runtime_error(at + ": the contact datasets differ in length");
  }
  s.contacts_.resize(k);
  for (std::size_t c = 0; c < k; ++c) {
    ContactRecord& r = s.contacts_[c];
    if (i[c] < 0 || j[c] < 0 || static_cast<std::size_t>(i[c]) >= s.ids_.size() ||
        static_cast<std::size_t>(j[c]) >= s.ids_.size() || state[c] < 0 || state[c] > 2) {
      throw std::runtime_error(at + ": contact " + std::to_string(c) + " refers to no grain or no state");
    }
    r.i = static_cast<std::uint32_t>(i[c]);
    r.j = static_cast<std::uint32_t>(j[c]);
    r.state = static_cast<ContactState>(state[c]);
    r.normal_contact = normal_contact[c];
    r.normal_lubrication = normal_lubrication[c];
    r.tangential = tangential[c];
    r.branch = branch[c];
    for (std::size_t d = 0; d < 3; ++d) r.image[d] = static_cast<std::int32_t>(image[3 * c + d]);
    r.overlap = s.radii_[r.i] + s.radii_[r.j] - r.branch.norm();
  }
  return s;
}

SnapshotView ArchivedSnapshot::view() const {
  SnapshotView v;
  v.clock = clock_;
  v.box = box_;
  // The model is not archived: the view has none (model() says so).
  v.set_particles(ids_, radii_, species_);
  v.set_positions(positions_);
  v.set_contacts(contacts_);
  return v;
}

}  // namespace thicket::observers
