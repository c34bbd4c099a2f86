// Claims to be a plugin but has no registration entry.
#include "thicket/framework/version.hpp"

extern "C" __attribute__((visibility("default"))) int thicket_plugin_abi() { return THICKET_PLUGIN_ABI; }

extern "C" __attribute__((visibility("default"))) const char* thicket_plugin_version() {
  return THICKET_VERSION;
}
