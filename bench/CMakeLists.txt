# Micro-benchmarks (Google Benchmark), built by the release preset:
#   cmake --build --preset release --target thicket_bench && build/release/bin/thicket_bench
find_package(benchmark REQUIRED)
add_executable(thicket_bench bench_physics_step.cpp bench_force_network.cpp bench_neighbour_list.cpp)
target_link_libraries(thicket_bench PRIVATE thicket::physics thicket::observers benchmark::benchmark thicket_warnings)
