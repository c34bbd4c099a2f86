// libFuzzer target: a scene as `thicket validate SCENE.yaml --set ...` reads it, up to the
// point where the run would build its particles.
//
// The input is the scene's YAML text; each line of it that starts with `#--set ` is also
// passed as a --set argument (the rest of the line, `key.path=value`), so the overrides are
// fuzzed with the file while the line stays a YAML comment. The steps are those of
// command_run (app/src/command_line.cpp) and SimulationRun's constructor
// (framework/src/simulation_run.cpp): the --set arguments parsed, the plugin list read (not
// loaded: a fuzzed path is not dlopen'ed), the scene loaded and validated against the
// registry of the built-in components (schemas, presets, the cross-key scene checks), the
// observers made with their triggers, and the run settings checked. make_physics is not
// called: it packs the particles, which takes time in proportion to particles.count.
// Nothing is written: the scene is a memfd, read through /proc/self/fd/N.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_input.hpp"
#include "thicket/app/scene_setup.hpp"
#include "thicket/framework/registry.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/framework/simulation_run.hpp"

namespace {

constexpr std::size_t max_input_bytes = 16 * 1024;
constexpr const char* set_prefix = "#--set ";

const thicket::Registry& builtin_registry() {
  static const thicket::Registry registry = [] {
    thicket::Registry built;
    thicket::app::register_builtins(built);
    return built;
  }();
  return registry;
}

std::vector<std::string> set_arguments(const std::string& text) {
  std::vector<std::string> sets;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind(set_prefix, 0) == 0) sets.push_back(line.substr(std::string_view(set_prefix).size()));
  }
  return sets;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > max_input_bytes) return -1;  // not added to the corpus
  const thicket::Registry& registry = builtin_registry();
  const thicket::fuzz::MemoryFile scene_file(data, size);
  const std::string text(reinterpret_cast<const char*>(data), size);
  thicket::fuzz::expect_refusal_at_most([&] {
    const std::vector<thicket::SceneOverride> overrides = thicket::app::parse_overrides(set_arguments(text));
    (void)thicket::scene_plugins(scene_file.path(), overrides);
    const thicket::Scene scene = thicket::load_scene(scene_file.path(), overrides, registry);
    for (const thicket::Settings& entry : scene.root.sections("observers")) {
      (void)registry.make_observer(entry.text("type"), entry);
      (void)thicket::observer_trigger(entry);
    }
    thicket::RunOptions options;
    options.output_path = "unused.h5";
    options.overwrite = true;  // as validate: no output file is looked at
    thicket::check_run_settings(scene.root, options);
  });
  return 0;
}
