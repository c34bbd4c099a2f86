# An observer plugin built out of tree against an installed thicket:
#   cmake --install build/release --prefix ~/.local/thicket
#   cmake -S observers/examples -B build/example -DCMAKE_PREFIX_PATH=$HOME/.local/thicket
#   cmake --build build/example
# and name build/example/example_observer.so under `plugins:` in a scene
# (docs/writing-an-observer.md).
cmake_minimum_required(VERSION 3.25)
project(thicket_example_observer VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# The plugin must be built against the thicket it is loaded into: same major.minor version
# (checked again at load time, with the plugin ABI number).
find_package(thicket 0.1 REQUIRED)

# MODULE: a library that is only ever loaded at run time, never linked against.
add_library(example_observer MODULE mean_speed_observer.cpp)
target_link_libraries(example_observer PRIVATE thicket::framework)
target_compile_options(example_observer PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
# No "lib" prefix: the scene names the file, `example_observer.so`.
set_target_properties(example_observer PROPERTIES PREFIX "")

include(GNUInstallDirs)
install(TARGETS example_observer LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/thicket/plugins)
