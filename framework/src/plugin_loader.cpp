#include "thicket/framework/plugin_loader.hpp"

#include <dlfcn.h>

#include <boost/dll/shared_library.hpp>
#include <stdexcept>
#include <string_view>

#include "thicket/framework/registry.hpp"
#include "thicket/framework/version.hpp"

namespace thicket {
namespace {

// The entry points THICKET_PLUGIN (plugin.hpp) defines.
using AbiFunction = int();
using VersionFunction = const char*();
using RegisterFunction = void(Registry&);

constexpr const char* abi_symbol = "thicket_plugin_abi";
constexpr const char* version_symbol = "thicket_plugin_version";
constexpr const char* register_symbol = "thicket_plugin_register";

// "0.1.0" -> "0.1": releases that share major.minor keep the plugin interface.
std::string_view major_minor(std::string_view version) {
  const std::size_t first_dot = version.find('.');
  if (first_dot == std::string_view::npos) {
    return version;
  }
  return version.substr(0, version.find('.', first_dot + 1));
}

boost::dll::shared_library open_library(const std::string& path) {
  boost::dll::fs::error_code error;
  // rtld_now: a plugin with unresolved symbols fails here, with dlerror naming the symbol,
  // rather than crashing when the symbol is first called in the middle of a run.
  boost::dll::shared_library library(path, error, boost::dll::load_mode::rtld_now);
  if (error || !library.is_loaded()) {
    // Boost.DLL leaves dlerror's text unread when the error_code overload fails.
    const char* reason = dlerror();
    throw std::runtime_error("cannot load plugin " + path + ": " +
                             (reason != nullptr ? std::string(reason) : error.message()));
  }
  return library;
}

void check_compatible(const boost::dll::shared_library& library, const std::string& path) {
  for (const char* symbol : {abi_symbol, version_symbol, register_symbol}) {
    if (!library.has(symbol)) {
      throw std::runtime_error(path + " is not a thicket plugin: it has no " + symbol + " symbol");
    }
  }
  const int plugin_abi = library.get<AbiFunction>(abi_symbol)();
  const char* plugin_version_text = library.get<VersionFunction>(version_symbol)();
  const std::string plugin_version = plugin_version_text != nullptr ? plugin_version_text : "unknown";
  if (plugin_abi != THICKET_PLUGIN_ABI || major_minor(plugin_version) != major_minor(THICKET_VERSION)) {
    throw std::runtime_error(path + " was built for thicket ABI " + std::to_string(plugin_abi) +
                             " / version " + plugin_version + ", this is ABI " +
                             std::to_string(THICKET_PLUGIN_ABI) + " / " + THICKET_VERSION +
                             ": rebuild the plugin against this thicket");
  }
}

}  // namespace

struct PluginLibraries::Libraries {
  std::vector<boost::dll::shared_library> loaded;
};

PluginLibraries::PluginLibraries() : libraries_(std::make_unique<Libraries>()) {}

PluginLibraries::~PluginLibraries() = default;

void PluginLibraries::load(const std::string& path, Registry& registry) {
  boost::dll::shared_library library = open_library(path);
  check_compatible(library, path);
  auto& register_components = library.get<RegisterFunction>(register_symbol);
  // Kept loaded before registering: a registration that fails half way may already have
  // left factories in the registry that point into the library.
  libraries_->loaded.push_back(std::move(library));
  try {
    register_components(registry);
  } catch (const std::exception& error) {
    throw std::runtime_error("plugin " + path + " failed to register: " + error.what());
  }
}

std::size_t PluginLibraries::size() const { return libraries_->loaded.size(); }

}  // namespace thicket
