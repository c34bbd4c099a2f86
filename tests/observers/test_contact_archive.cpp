#include "thicket/observers/contact_archive.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace thicket::observers {
namespace {

// Two snapshots of three grains written through the HDF5 sink and read back field by field.
TEST(ContactArchive, StoredSnapshotsReadBackExactly) {
  const auto path = std::filesystem::temp_directory_path() / "thicket_contact_archive_test.h5";
  std::filesystem::remove(path);
  const std::vector<std::uint64_t> ids{7, 8, 9};
  const std::vector<double> radii{0.5, 0.5, 0.7};
  const std::vector<std::uint8_t> species{0, 0, 1};
  const std::vector<Vec3> positions{{0.1, 0.2, 0.3}, {1.0, 0.2, 0.3}, {2.1, 0.25, 0.3}};
  std::vector<ContactRecord> contacts(2);
  contacts[0] = {.i = 0, .j = 1, .branch = Vec3(0.9, 0, 0), .image = {0, 0, 0}, .normal_contact = 1.5,
                 .normal_lubrication = 0.25, .tangential = Vec3(0, 0.1, 0), .state = ContactState::sticking};
  contacts[1] = {.i = 1, .j = 2, .branch = Vec3(1.1, 0.05, 0), .image = {1, -1, 0}, .normal_contact = 2.0,
                 .state = ContactState::sliding};
  SnapshotView view;
  view.set_particles(ids, radii, species);
  view.set_positions(positions);
  view.set_contacts(contacts);
  view.box.size = Vec3(5, 6, 7);
  view.box.shear_offset = 0.75;
  view.box.shear_rate = 1.0;
  {
    Hdf5Output output(path.string(), Hdf5Output::Mode::create_new);
    ContactArchiveWriter writer;
    Sink& group = output.root().group("net");
    view.clock = {10, 0.1, 0.1};
    writer.write(view, group);
    view.clock = {20, 0.2, 0.2};
    contacts.pop_back();
    view.set_contacts(contacts);
    writer.write(view, group);
    EXPECT_EQ(writer.kept(), 2);
  }
  const Hdf5Input input(path.string());
  EXPECT_EQ(ArchivedSnapshot::count(input, "/net"), 2);
  const ArchivedSnapshot first = ArchivedSnapshot::read(input, "/net", 0);
  const SnapshotView a = first.view();
  EXPECT_EQ(a.clock.step, 10);
  EXPECT_EQ(std::vector<std::uint64_t>(a.ids().begin(), a.ids().end()), ids);
  EXPECT_EQ(a.species()[2], 1);
  EXPECT_EQ(a.positions()[2], positions[2]);
  EXPECT_EQ(a.box.size, Vec3(5, 6, 7));
  EXPECT_EQ(a.box.shear_offset, 0.75);
  EXPECT_EQ(a.box.shear_rate, 1.0);
  ASSERT_EQ(a.contacts().size(), 2u);
  EXPECT_EQ(a.contacts()[1].image, (std::array<std::int32_t, 3>{1, -1, 0}));
  EXPECT_EQ(a.contacts()[1].state, ContactState::sliding);
  EXPECT_EQ(a.contacts()[0].tangential, Vec3(0, 0.1, 0));
  EXPECT_EQ(a.contacts()[0].normal_total(), 1.75);
  EXPECT_DOUBLE_EQ(a.contacts()[0].overlap, 0.1);  // a_i + a_j - |branch|
  // Positions and contacts are all an archive holds: no velocities, no stress, no model.
  EXPECT_THROW((void)a.velocities(), UnrequestedSnapshotData);
  EXPECT_THROW((void)a.stress(), UnrequestedSnapshotData);
  EXPECT_FALSE(a.has_model());
  const ArchivedSnapshot last = ArchivedSnapshot::read(input, "/net", -1);
  EXPECT_EQ(last.index(), 1);
  EXPECT_EQ(last.view().contacts().size(), 1u);
  EXPECT_THROW((void)ArchivedSnapshot::read(input, "/net", 2), std::runtime_error);
  EXPECT_THROW((void)ArchivedSnapshot::read(input, "/nothing", -1), std::runtime_error);
  std::filesystem::remove(path);
}


// A damaged or hand-made file is refused with a message (found by fuzz/fuzz_readers; the
// inputs are fuzz/corpus/readers/crash-*.h5): grains whose radius list is shorter than the ids
// (the overlap read past it), a step that no int64 holds (the cast was undefined), a box that
// does not hold 3 values (an out_of_range with no message for the user).
struct DamagedSnapshot {
  std::vector<double> radius{0.5, 0.5};
  double step = 10.0;
  std::vector<double> box{4.0, 4.0, 4.0};
};

std::string write_damaged_snapshot(const std::string& name, const DamagedSnapshot& damage) {
  const auto path = (std::filesystem::temp_directory_path() / name).string();
  std::filesystem::remove(path);
  Hdf5Output output(path, Hdf5Output::Mode::create_new);
  Sink& group = output.root().group("net");
  Sink& grains = group.group("grains");
  grains.write("id", std::vector<std::int64_t>{0, 1}, {2});
  grains.write("radius", damage.radius, {damage.radius.size()});
  grains.write("species", std::vector<std::int64_t>{0, 0}, {2});
  Sink& at = group.group("snapshot_0");
  for (const char* key : {"strain", "time", "shear_offset", "shear_rate"}) at.set_attribute(key, 0.5);
  at.set_attribute("step", damage.step);
  at.write("box_size", damage.box, {damage.box.size()});
  at.write("position", std::vector<double>{0.5, 0.5, 0.5, 1.4, 0.5, 0.5}, {2, 3});
  for (const char* key : {"i", "state"}) at.write(key, std::vector<std::int64_t>{0}, {1});
  at.write("j", std::vector<std::int64_t>{1}, {1});
  for (const char* key : {"normal_contact", "normal_lubrication"}) at.write(key, std::vector<double>{1.0}, {1});
  for (const char* key : {"tangential", "branch"}) at.write(key, std::vector<double>{0.9, 0.0, 0.0}, {1, 3});
  at.write("image", std::vector<std::int64_t>{0, 0, 0}, {1, 3});
  return path;
}

std::string refusal(const std::string& path) {
  try {
    (void)ArchivedSnapshot::read(Hdf5Input(path), "/net", -1);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "(read)";
}

TEST(ContactArchive, DamagedSnapshotsAreRefusedWithAMessage) {
  EXPECT_EQ(refusal(write_damaged_snapshot("thicket_archive_valid.h5", {})), "(read)");
  EXPECT_NE(refusal(write_damaged_snapshot("thicket_archive_radius.h5", {.radius = {0.5}})).find(
                "id, radius and species differ in length"),
            std::string::npos);
  EXPECT_NE(refusal(write_damaged_snapshot("thicket_archive_step.h5", {.step = 1e300})).find("is not a step count"),
            std::string::npos);
  EXPECT_NE(refusal(write_damaged_snapshot("thicket_archive_box.h5", {.box = {}})).find("does not hold 3 values"),
            std::string::npos);
}

}  // namespace
}  // namespace thicket::observers
