#include "thicket/physics/final_state.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "thicket/framework/hdf5_output.hpp"

namespace thicket::physics {
namespace {

// /final/shear_offset may be a 1-element dataset; an empty one is refused with a message, not
// an out_of_range (found by fuzz/fuzz_readers: fuzz/corpus/readers/crash-empty-box-size-and-shear-offset.h5).
TEST(FinalState, AnEmptyShearOffsetDatasetIsRefusedWithAMessage) {
  const auto path = (std::filesystem::temp_directory_path() / "thicket_final_state_empty_offset.h5").string();
  std::filesystem::remove(path);
  {
    Hdf5Output output(path, Hdf5Output::Mode::create_new);
    Sink& final_group = output.root().group("final");
    final_group.write("id", std::vector<std::int64_t>{0}, {1});
    final_group.write("position", std::vector<double>{0.5, 0.5, 0.5}, {1, 3});
    final_group.write("diameter", std::vector<double>{1.0}, {1});
    final_group.write("box_size", std::vector<double>{2.0, 2.0, 2.0}, {3});
    final_group.write("shear_offset", std::vector<double>{}, {0});
  }
  try {
    (void)read_final_state(path);
    FAIL() << "an empty /final/shear_offset was read";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/final/shear_offset does not hold 1 value"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace thicket::physics
