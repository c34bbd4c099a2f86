#include <dlfcn.h>
#include <link.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "thicket/framework/plugin_loader.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/framework/version.hpp"

namespace thicket {
namespace {

// Built by tests/framework/plugin_fixtures/CMakeLists.txt.
std::string fixture(const std::string& name) {
  return std::string(THICKET_BINARY_DIR) + "/tests/plugin_fixtures/" + name + ".so";
}

// The message of the std::runtime_error loading `path` throws ("" if it loads).
std::string load_error(const std::string& path) {
  PluginLibraries plugins;
  Registry registry;
  try {
    plugins.load(path, registry);
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(plugins.size(), 0u);
    return error.what();
  }
  return "";
}

TEST(PluginLoader, LoadsAPluginAndKeepsItLoaded) {
  const std::string path = fixture("fixture_good_plugin");
  PluginLibraries plugins;  // declared first: outlives what the registry builds from it
  Registry registry;
  ASSERT_FALSE(registry.has_observer("fixture_probe"));
  plugins.load(path, registry);
  EXPECT_EQ(plugins.size(), 1u);
  EXPECT_TRUE(registry.has_observer("fixture_probe"));
  // RTLD_NOLOAD only answers whether the library is already in the process.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  EXPECT_NE(handle, nullptr);
  if (handle != nullptr) {
    dlclose(handle);
  }
}

TEST(PluginLoader, NamesAMissingFile) {
  const std::string path = fixture("no_such_plugin");
  const std::string message = load_error(path);
  EXPECT_EQ(message.rfind("cannot load plugin " + path + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("No such file"), std::string::npos) << message;  // dlerror's reason
}

TEST(PluginLoader, RejectsASharedObjectThatIsNoPlugin) {
  const std::string path = fixture("fixture_not_a_plugin");
  EXPECT_EQ(load_error(path), path + " is not a thicket plugin: it has no thicket_plugin_abi symbol");
}

TEST(PluginLoader, RejectsASystemLibrary) {
  // Any ordinary library will do; the C math library is on every Linux system. Its full path
  // comes from the dynamic loader (plugin paths are paths, not names searched for).
  void* libm = dlopen("libm.so.6", RTLD_NOW);
  ASSERT_NE(libm, nullptr);
  link_map* map = nullptr;
  ASSERT_EQ(dlinfo(libm, RTLD_DI_LINKMAP, &map), 0);
  const std::string path = map->l_name;
  dlclose(libm);
  EXPECT_EQ(load_error(path), path + " is not a thicket plugin: it has no thicket_plugin_abi symbol");
}

TEST(PluginLoader, NamesTheMissingEntryPoint) {
  const std::string path = fixture("fixture_no_register");
  EXPECT_EQ(load_error(path), path + " is not a thicket plugin: it has no thicket_plugin_register symbol");
}

TEST(PluginLoader, ReportsUnresolvedSymbolsAtLoadTime) {
  const std::string path = fixture("fixture_unresolved");
  const std::string message = load_error(path);
  EXPECT_EQ(message.rfind("cannot load plugin " + path + ": ", 0), 0u) << message;
  EXPECT_NE(message.find("thicket_fixture_function_nobody_defines"), std::string::npos) << message;
}

TEST(PluginLoader, RejectsAnotherAbi) {
  const std::string path = fixture("fixture_wrong_abi");
  EXPECT_EQ(load_error(path), path + " was built for thicket ABI 999 / version " + THICKET_VERSION +
                                  ", this is ABI " + std::to_string(THICKET_PLUGIN_ABI) + " / " +
                                  THICKET_VERSION + ": rebuild the plugin against this thicket");
}

TEST(PluginLoader, RejectsAnotherMinorVersion) {
  const std::string path = fixture("fixture_wrong_version");
  EXPECT_EQ(load_error(path), path + " was built for thicket ABI " + std::to_string(THICKET_PLUGIN_ABI) +
                                  " / version 999.0.0, this is ABI " + std::to_string(THICKET_PLUGIN_ABI) +
                                  " / " + THICKET_VERSION + ": rebuild the plugin against this thicket");
}

TEST(PluginLoader, AcceptsAnotherPatchRelease) {
  EXPECT_EQ(load_error(fixture("fixture_other_patch")), "");
}

}  // namespace
}  // namespace thicket
