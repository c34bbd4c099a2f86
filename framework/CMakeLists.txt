# thicket::framework: scenes, parameters, triggers, scheduler, observers' interface, output, plugins.
configure_file(include/thicket/framework/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/thicket/framework/version.hpp @ONLY)

thicket_add_library(framework
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE HDF5::HDF5 Boost::filesystem ${CMAKE_DL_LIBS})
# The generated version.hpp is a public header too.
target_include_directories(thicket_framework PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
# The public headers use C++20 (std::span): the exported target says so, so plugins get it too.
target_compile_features(thicket_framework PUBLIC cxx_std_20)
