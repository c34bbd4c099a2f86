#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "thicket/framework/config_error.hpp"
#include "thicket/framework/scene.hpp"

namespace thicket {
namespace {

std::string write_scene(const std::string& name, const std::string& text) {
  const auto path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

// yaml-cpp 0.7's LoadAll never returned on a ',' outside a flow collection:
// `thicket validate` on such a file hung, growing (found by fuzz/fuzz_scene_loader; the input
// is fuzz/corpus/scene_loader/timeout-a-lone-comma.yaml). Each now ends: the lone comma is an
// empty scene, a stray one after a scene's document is nothing to ignore.
TEST(SceneDocuments, AStrayFlowIndicatorEndsTheDocumentsInsteadOfHanging) {
  try {
    (void)scene_plugins(write_scene("thicket_scene_lone_comma.yaml", ","), {});
    FAIL() << "a lone comma was a scene";
  } catch (const ConfigError& error) {
    EXPECT_EQ(error.got(), "an empty document") << error.what();
  }
  EXPECT_TRUE(scene_plugins(write_scene("thicket_scene_stray_comma.yaml", "plugins: []\n---\n,\n"), {}).empty());
}

}  // namespace
}  // namespace thicket
