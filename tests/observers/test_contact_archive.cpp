#include "thicket/observers/contact_archive.hpp"

#include <gtest/gtest.h>

#include <filesystem>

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
  view.ids = ids;
  view.radii = radii;
  view.species = species;
  view.positions = positions;
  view.contacts = contacts;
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
    view.contacts = contacts;
    writer.write(view, group);
    EXPECT_EQ(writer.kept(), 2);
  }
  const Hdf5Input input(path.string());
  EXPECT_EQ(ArchivedSnapshot::count(input, "/net"), 2);
  const ArchivedSnapshot first = ArchivedSnapshot::read(input, "/net", 0);
  const SnapshotView a = first.view();
  EXPECT_EQ(a.clock.step, 10);
  EXPECT_EQ(std::vector<std::uint64_t>(a.ids.begin(), a.ids.end()), ids);
  EXPECT_EQ(a.species[2], 1);
  EXPECT_EQ(a.positions[2], positions[2]);
  EXPECT_EQ(a.box.size, Vec3(5, 6, 7));
  EXPECT_EQ(a.box.shear_offset, 0.75);
  ASSERT_EQ(a.contacts.size(), 2u);
  EXPECT_EQ(a.contacts[1].image, (std::array<std::int32_t, 3>{1, -1, 0}));
  EXPECT_EQ(a.contacts[1].state, ContactState::sliding);
  EXPECT_EQ(a.contacts[0].tangential, Vec3(0, 0.1, 0));
  EXPECT_EQ(a.contacts[0].normal_total(), 1.75);
  EXPECT_DOUBLE_EQ(a.contacts[0].overlap, 0.1);  // a_i + a_j - |branch|
  const ArchivedSnapshot last = ArchivedSnapshot::read(input, "/net", -1);
  EXPECT_EQ(last.index(), 1);
  EXPECT_EQ(last.view().contacts.size(), 1u);
  EXPECT_THROW((void)ArchivedSnapshot::read(input, "/net", 2), std::runtime_error);
  EXPECT_THROW((void)ArchivedSnapshot::read(input, "/nothing", -1), std::runtime_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace thicket::observers
