// Steps of the DEM through the public interface (scene -> registry -> physics module), so the
// figure is what a run pays per step, at several particle counts and with each force term.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "thicket/framework/registry.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/physics/components.hpp"

namespace {

std::unique_ptr<thicket::PhysicsModule> make_module(int particles, const std::string& forces, double phi,
                                                    int threads = 1) {
  const auto path = std::filesystem::temp_directory_path() / ("thicket_bench_" + std::to_string(particles) + ".yaml");
  {
    std::ofstream scene(path);
    scene << "seed: 1\nparticles: {count: " << particles << ", diameters: [1.0, 1.4]}\n"
          << "volume_fraction: " << phi << "\nflow: {shear_rate: 1.0, stokes_number: 0.1}\n"
          << "forces: " << forces << "\nintegrator: {threads: " << threads << "}\nrun: {steps: 1}\n";
  }
  thicket::Registry registry;
  thicket::physics::register_components(registry);
  const thicket::Scene scene = thicket::load_scene(path.string(), {}, registry);
  auto module = registry.make_physics(scene.root);
  std::filesystem::remove(path);
  return module;
}

void run_steps(benchmark::State& state, const std::string& forces, double phi = 0.3, int threads = 1) {
  const auto particles = static_cast<int>(state.range(0));
  auto module = make_module(particles, forces, phi, threads);
  module->advance(100);  // leave the packing's first neighbour-list builds out of the timing
  constexpr int steps_per_iteration = 50;
  for (auto _ : state) module->advance(steps_per_iteration);
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(particles) * steps_per_iteration * static_cast<double>(state.iterations()),
      benchmark::Counter::kIsRate);
}

void BM_ContactAndDrag(benchmark::State& state) { run_steps(state, "{contact: {stiffness: 1.0e4}, drag: {}}"); }
void BM_ContactOnly(benchmark::State& state) { run_steps(state, "{contact: {stiffness: 1.0e4}}"); }
void BM_DragOnly(benchmark::State& state) { run_steps(state, "{drag: {}}"); }
void BM_ContactDragLubricationNormal(benchmark::State& state) {
  run_steps(state, "{contact: {stiffness: 1.0e4}, drag: {}, lubrication: {model: normal}}");
}
void BM_ContactDragLubricationFull(benchmark::State& state) {
  run_steps(state, "{contact: {stiffness: 1.0e4}, drag: {}, lubrication: {model: full}}");
}

// Dense (phi = 0.55, about 3 contacts per sphere): what friction with its history costs over
// the frictionless fast path, on the same packing.
void BM_DenseFrictionless(benchmark::State& state) {
  run_steps(state, "{contact: {stiffness: 1.0e4}, drag: {}}", 0.55);
}
void BM_DenseFrictional(benchmark::State& state) {
  run_steps(state, "{contact: {stiffness: 1.0e4, friction: 0.5}, drag: {}}", 0.55);
}

// The same on T threads (second argument): the pair loops split into T ranges.
void BM_DenseFrictionalThreads(benchmark::State& state) {
  run_steps(state, "{contact: {stiffness: 1.0e4, friction: 0.5}, drag: {}}", 0.55, static_cast<int>(state.range(1)));
}
void BM_DenseLubricatedThreads(benchmark::State& state) {
  run_steps(state, "{contact: {stiffness: 1.0e4, friction: 0.5}, drag: {}, lubrication: {model: normal}}", 0.55,
            static_cast<int>(state.range(1)));
}

BENCHMARK(BM_DenseFrictionalThreads)->Args({2000, 1})->Args({2000, 2})->Args({20000, 1})->Args({20000, 2})
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DenseLubricatedThreads)->Args({2000, 1})->Args({2000, 2})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DenseFrictionless)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DenseFrictional)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactAndDrag)->Arg(500)->Arg(2000)->Arg(8000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactOnly)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragOnly)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactDragLubricationNormal)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ContactDragLubricationFull)->Arg(2000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
