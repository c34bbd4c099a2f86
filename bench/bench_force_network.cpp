// The cost of the force_network observer's default analyses on the paper's system size: one
// snapshot of 1872 spheres (1372 + 500) sheared at phi = 0.55 with friction, against the cost
// of simulating one strain unit of the same scene (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

#include "thicket/framework/registry.hpp"
#include "thicket/framework/scene.hpp"
#include "thicket/graphs/network_statistics.hpp"
#include "thicket/physics/components.hpp"

namespace {

struct ShearedPacking {
  std::unique_ptr<thicket::PhysicsModule> module;
  ShearedPacking() {
    const auto path = std::filesystem::temp_directory_path() / "thicket_bench_network.yaml";
    {
      std::ofstream scene(path);
      scene << "seed: 3\nparticles: {count: 1872, diameters: [1.0, 1.4], density: 0.04}\n"
            << "volume_fraction: 0.55\nflow: {shear_rate: 1.0}\n"
            << "forces: {contact: {stiffness: 1.0e5, friction: 0.5}, drag: {}}\nrun: {steps: 1}\n";
    }
    thicket::Registry registry;
    thicket::physics::register_components(registry);
    const thicket::Scene scene = thicket::load_scene(path.string(), {}, registry);
    module = registry.make_physics(scene.root);
    std::filesystem::remove(path);
    module->advance(2000);  // let shear build a contact network
  }
};

ShearedPacking& packing() {
  static ShearedPacking instance;  // built once for all benchmarks of this file
  return instance;
}

void BM_ForceNetworkDefaultAnalyses(benchmark::State& state) {
  const thicket::SnapshotView& snapshot = packing().module->snapshot(thicket::Need::positions | thicket::Need::contacts);
  for (auto _ : state) {
    const thicket::graphs::ForceNetwork network = thicket::graphs::build_force_network(snapshot);
    for (const char* name : {"all", "strong"}) {
      benchmark::DoNotOptimize(thicket::graphs::network_statistics(thicket::graphs::named_subnetwork(network, name)));
    }
  }
  state.counters["contacts"] = static_cast<double>(snapshot.contacts().size());
}

void BM_SimulationStepsOfTheSameScene(benchmark::State& state) {
  auto& module = *packing().module;
  for (auto _ : state) module.advance(100);
  state.counters["strain_per_iteration"] = 100 * module.timestep() * module.shear_rate();
}

BENCHMARK(BM_ForceNetworkDefaultAnalyses)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulationStepsOfTheSameScene)->Unit(benchmark::kMillisecond);

}  // namespace
