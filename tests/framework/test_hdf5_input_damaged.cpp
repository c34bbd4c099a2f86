#include <hdf5.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "thicket/framework/hdf5_output.hpp"

namespace thicket {
namespace {

// A damaged variable-length text whose stored length says 2 GiB is refused before libhdf5
// allocates and fills that much (found by fuzz/fuzz_readers, which took 30 s and 2 GB on it;
// the input is fuzz/corpus/readers/slow-scene-text-length-1.7GB.h5).
TEST(Hdf5InputDamaged, ATextLongerThanTheFileIsRefused) {
  const auto path = (std::filesystem::temp_directory_path() / "thicket_hdf5_input_damaged_text.h5").string();
  std::filesystem::remove(path);
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    output.root().write_text("scene", "seed: 1\n");
  }
  EXPECT_EQ(Hdf5Input(path).read_text("scene"), "seed: 1\n");
  haddr_t offset = HADDR_UNDEF;
  {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    const hid_t dataset = H5Dopen2(file, "scene", H5P_DEFAULT);
    offset = H5Dget_offset(dataset);
    H5Dclose(dataset);
    H5Fclose(file);
  }
  ASSERT_NE(offset, HADDR_UNDEF);
  {
    std::fstream file(path, std::ios::binary | std::ios::in | std::ios::out);
    file.seekp(static_cast<std::streamoff>(offset));
    const char length[4] = {0, 0, 0, static_cast<char>(0x7f)};  // 0x7f000000 bytes
    file.write(length, 4);
  }
  try {
    (void)Hdf5Input(path).read_text("scene");
    FAIL() << "the damaged text was read";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("the file is damaged"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace thicket

namespace thicket {
namespace {

// A dataspace that claims far more values than the file stores for the dataset is refused
// before a buffer is sized for it (found by fuzz/fuzz_readers: 7.9e18 diameters in 32 bytes,
// a std::length_error; the input is fuzz/corpus/readers/crash-diameter-shape-7.9e18.h5).
TEST(Hdf5InputDamaged, AShapeBeyondTheStoredDataIsRefused) {
  const std::string input = std::string(THICKET_SOURCE_DIR) + "/fuzz/corpus/readers/crash-diameter-shape-7.9e18.h5";
  try {
    (void)Hdf5Input(input).read_reals("/final/diameter");
    FAIL() << "the damaged shape was read";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("bytes of storage (the file is damaged)"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace thicket
