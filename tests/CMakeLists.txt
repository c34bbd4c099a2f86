find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per library folder; each test file sits beside the concept it tests.
function(thicket_add_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target thicket_tests_${folder})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest_main thicket_warnings)
  target_compile_definitions(${target} PRIVATE
    THICKET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    THICKET_BINARY_DIR="${PROJECT_BINARY_DIR}"
    THICKET_CLI="$<TARGET_FILE:thicket>")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

thicket_add_test_folder(framework thicket::framework HDF5::HDF5)
# Stand-in plugins (good, wrong ABI, not a plugin, ...) loaded by tests/framework/test_plugin_loader.cpp.
add_subdirectory(framework/plugin_fixtures)
thicket_add_test_folder(physics thicket::physics)
# The example force plugin (physics/examples), also built here: tests/physics/force_plugin_test.cpp
# loads it as a scene would and checks its force against the analytic law.
add_library(fixture_example_repulsion MODULE ${PROJECT_SOURCE_DIR}/physics/examples/electrostatic_repulsion.cpp)
set_target_properties(fixture_example_repulsion PROPERTIES PREFIX "" OUTPUT_NAME example_repulsion
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/plugin_fixtures)
target_link_libraries(fixture_example_repulsion PRIVATE thicket::physics thicket_warnings)
add_dependencies(thicket_tests_physics fixture_example_repulsion)
thicket_add_test_folder(graphs thicket::graphs)
# fit_command is tested here too, beside the fits it prints.
thicket_add_test_folder(analysis thicket::analysis thicket::app)
thicket_add_test_folder(observers thicket::observers thicket::physics)
thicket_add_test_folder(app thicket::app thicket::physics thicket::observers HDF5::HDF5)

# Script-driven tests (real command-line runs) live in tests/cli/.
add_subdirectory(cli)
add_subdirectory(validation)
add_subdirectory(stability)
