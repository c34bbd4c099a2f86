cmake_minimum_required(VERSION 3.25)
project(thicket VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Discrete-element simulations of sheared dense suspensions and their force networks")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# The thicket libraries are shared: a plugin loaded at run time must see the same Registry,
# Observer vtables and framework symbols as the host, not a private static copy.
set(BUILD_SHARED_LIBS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(GNUInstallDirs)
# Installed binaries find the installed libraries; build-tree binaries keep their build RPATH.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

option(THICKET_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(THICKET_BUILD_TESTS "Build the test suite" ON)
option(THICKET_BUILD_BENCHMARKS "Build the micro-benchmarks" OFF)
option(THICKET_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (clang only; the fuzz preset)" OFF)

include(cmake/ThicketWarnings.cmake)
include(cmake/ThicketVersion.cmake)
include(cmake/ThicketLibrary.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS CXX)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options filesystem graph)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Highway (libhwy-dev): its headers only (physics/src/pair_kernels.cpp says why).
find_path(THICKET_HWY_INCLUDE_DIR hwy/highway.h REQUIRED)

# Dependencies point one way: framework <- physics, framework <- graphs <- observers <- app.
add_subdirectory(framework)
add_subdirectory(physics)
add_subdirectory(graphs)
add_subdirectory(analysis)
add_subdirectory(observers)
add_subdirectory(app)

if(THICKET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(THICKET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(THICKET_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()

include(cmake/ThicketInstall.cmake)
