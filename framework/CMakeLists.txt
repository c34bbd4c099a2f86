# thicket::framework: scenes, parameters, triggers, scheduler, observers' interface, output, plugins.
configure_file(include/thicket/framework/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/thicket/framework/version.hpp @ONLY)

file(GLOB THICKET_FRAMEWORK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(thicket_framework ${THICKET_FRAMEWORK_SOURCES})
add_library(thicket::framework ALIAS thicket_framework)
set_target_properties(thicket_framework PROPERTIES EXPORT_NAME framework OUTPUT_NAME thicket_framework)
target_include_directories(thicket_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The public headers use C++20 (std::span): the exported target says so, so plugins get it too.
target_compile_features(thicket_framework PUBLIC cxx_std_20)
target_link_libraries(thicket_framework
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE thicket_warnings HDF5::HDF5 Boost::filesystem ${CMAKE_DL_LIBS})
