# thicket::framework: scenes, parameters, triggers, scheduler, observers' interface, output, plugins.
configure_file(include/thicket/framework/version.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/thicket/framework/version.hpp @ONLY)

thicket_add_library(framework
  PUBLIC Eigen3::Eigen yaml-cpp
  PRIVATE HDF5::HDF5 Boost::filesystem ${CMAKE_DL_LIBS})
# The commit is stamped at every build into a generated source (see cmake/WriteGitCommit.cmake).
set(git_commit_source ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(thicket_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${git_commit_source}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteGitCommit.cmake
  BYPRODUCTS ${git_commit_source}
  COMMENT "Stamping the git commit")
target_sources(thicket_framework PRIVATE ${git_commit_source})
add_dependencies(thicket_framework thicket_git_commit)
# The generated version.hpp is a public header too.
target_include_directories(thicket_framework PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
# The public headers use C++20 (std::span): the exported target says so, so plugins get it too.
target_compile_features(thicket_framework PUBLIC cxx_std_20)
