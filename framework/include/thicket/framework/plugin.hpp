#pragma once
// What a plugin includes to export itself. A plugin is a shared object built out of tree
// against the installed thicket (find_package(thicket)); it exports three C symbols:
//   thicket_plugin_abi        -> the THICKET_PLUGIN_ABI it was compiled against
//   thicket_plugin_version    -> the thicket version string it was compiled against
//   thicket_plugin_register   -> adds its components to the run's Registry
// Write `THICKET_PLUGIN(my_register_function)` once in one source file of the plugin.
#include "thicket/framework/registry.hpp"
#include "thicket/framework/version.hpp"

#define THICKET_PLUGIN(register_function)                                          \
  extern "C" __attribute__((visibility("default"))) int thicket_plugin_abi() {      \
    return THICKET_PLUGIN_ABI;                                                      \
  }                                                                                 \
  extern "C" __attribute__((visibility("default"))) const char* thicket_plugin_version() { \
    return THICKET_VERSION;                                                         \
  }                                                                                 \
  extern "C" __attribute__((visibility("default"))) void thicket_plugin_register(   \
      thicket::Registry& registry) {                                                \
    register_function(registry);                                                    \
  }
