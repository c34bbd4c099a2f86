# A force-term plugin built out of tree against an installed thicket:
#   cmake --install build/release --prefix ~/.local/thicket
#   cmake -S physics/examples -B build/force-example -DCMAKE_PREFIX_PATH=$HOME/.local/thicket
#   cmake --build build/force-example
# and name build/force-example/example_repulsion.so under `plugins:` in a scene
# (docs/writing-a-force.md).
cmake_minimum_required(VERSION 3.25)
project(thicket_example_force VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Same major.minor as the thicket that loads it (checked again at load time, with the ABI).
find_package(thicket 0.1 REQUIRED)

# MODULE: loaded at run time, never linked against. A force term links the physics library
# (its ForceTerm interface), which brings the framework.
add_library(example_repulsion MODULE electrostatic_repulsion.cpp)
target_link_libraries(example_repulsion PRIVATE thicket::physics)
target_compile_options(example_repulsion PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
set_target_properties(example_repulsion PROPERTIES PREFIX "")

include(GNUInstallDirs)
install(TARGETS example_repulsion LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/thicket/plugins)
