// A plugin claiming the ABI and version given by FIXTURE_ABI and FIXTURE_VERSION (see
// CMakeLists.txt), written out by hand because THICKET_PLUGIN always claims the current ones.
#include "thicket/framework/registry.hpp"

extern "C" __attribute__((visibility("default"))) int thicket_plugin_abi() { return FIXTURE_ABI; }

extern "C" __attribute__((visibility("default"))) const char* thicket_plugin_version() {
  return FIXTURE_VERSION;
}

extern "C" __attribute__((visibility("default"))) void thicket_plugin_register(thicket::Registry& registry) {
  (void)registry;
}
