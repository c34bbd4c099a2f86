#pragma once
#include <memory>
#include <string>
#include <vector>

namespace thicket {

class Registry;

// Loads observer plugins (shared objects) and keeps them loaded. Declare it before the
// Registry and before any object made from a plugin, so the code outlives its objects.
class PluginLibraries {
 public:
  PluginLibraries();
  ~PluginLibraries();
  PluginLibraries(const PluginLibraries&) = delete;
  PluginLibraries& operator=(const PluginLibraries&) = delete;

  // Loads `path`, checks its ABI and version against this thicket, and calls its register
  // entry. Throws std::runtime_error saying what failed (not found, not a plugin, ABI mismatch).
  void load(const std::string& path, Registry& registry);
  [[nodiscard]] std::size_t size() const;

 private:
  struct Libraries;
  std::unique_ptr<Libraries> libraries_;
};

}  // namespace thicket
