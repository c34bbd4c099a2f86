// One neighbour-list build (cell structure + pair search) on its own, at the volume fractions
// of dense suspensions, so that a change to the cell structure can be timed apart from the
// force loops, which dominate a step (bench_physics_step.cpp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "thicket/physics/lees_edwards_box.hpp"
#include "thicket/physics/neighbour_list.hpp"
#include "thicket/physics/spatial_order.hpp"

namespace {

using thicket::Vec3;

// `count` bidisperse spheres (d = 1 and 1.4, equal volumes) placed uniformly at random in a
// cube at volume fraction `phi` (overlaps do not change what a build costs), in the spatial
// order a run keeps them in.
struct Cloud {
  std::vector<Vec3> positions;
  std::vector<double> radii;
  Vec3 box;
};

Cloud random_cloud(int count, double phi) {
  // Equal volumes: 1.4^3 = 2.744 small spheres per large one.
  const double large_fraction = 1.0 / (1.0 + 1.4 * 1.4 * 1.4);
  std::vector<double> radii;
  double volume = 0.0;
  for (int k = 0; k < count; ++k) {
    // Every 1 / large_fraction-th sphere is a large one.
    const bool large = std::floor((k + 1) * large_fraction) > std::floor(k * large_fraction);
    const double radius = large ? 0.7 : 0.5;
    radii.push_back(radius);
    volume += 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  }
  const double side = std::cbrt(volume / phi);
  std::mt19937_64 engine(7);
  const auto unit = [&] { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
  std::vector<Vec3> positions;
  for (int k = 0; k < count; ++k) positions.emplace_back(unit() * side, unit() * side, unit() * side);
  Cloud cloud{{}, {}, Vec3(side, side, side)};
  for (const std::size_t k : thicket::physics::spatial_order(positions, cloud.box, 1.4)) {
    cloud.positions.push_back(positions[k]);
    cloud.radii.push_back(radii[k]);
  }
  return cloud;
}

// Volume fraction in percent as the second argument; skin 0.15 (the default), no reach, the
// box sheared to a third of L_x so that the shifted image layer is searched too.
void BM_NeighbourListBuild(benchmark::State& state) {
  const Cloud cloud = random_cloud(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)) / 100.0);
  const thicket::physics::LeesEdwardsBox box(cloud.box, 1.0, cloud.box.x() / 3.0);
  thicket::physics::NeighbourList list(0.0, 0.15);
  for (auto _ : state) {
    list.build(cloud.positions, cloud.radii, box);
    benchmark::DoNotOptimize(list.pairs().data());
  }
  state.counters["pairs_per_sphere"] = static_cast<double>(list.pairs().size()) / static_cast<double>(state.range(0));
  state.counters["spheres_per_s"] = benchmark::Counter(
      static_cast<double>(state.range(0)) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_NeighbourListBuild)
    ->Args({500, 50})->Args({500, 64})->Args({10000, 50})->Args({10000, 64})->Args({100000, 50})->Args({100000, 64})
    ->Unit(benchmark::kMillisecond);

}  // namespace
