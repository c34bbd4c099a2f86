# Stand-in plugins that tests/framework/test_plugin_loader.cpp loads: one that works, and one
# for each way a shared object can fail to be a usable plugin. They are MODULE libraries with
# fixed names in one folder so the test finds them under THICKET_BINARY_DIR.
set(fixture_dir ${PROJECT_BINARY_DIR}/tests/plugin_fixtures)

function(thicket_add_plugin_fixture name source)
  add_library(${name} MODULE ${source})
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${fixture_dir})
  target_link_libraries(${name} PRIVATE thicket::framework thicket_warnings)
  target_compile_definitions(${name} PRIVATE ${ARGN})
  if(TARGET thicket_tests_framework)
    add_dependencies(thicket_tests_framework ${name})
  endif()
endfunction()

thicket_add_plugin_fixture(fixture_good_plugin good_plugin.cpp)
thicket_add_plugin_fixture(fixture_wrong_abi versioned_plugin.cpp
  FIXTURE_ABI=999 FIXTURE_VERSION="${PROJECT_VERSION}")
thicket_add_plugin_fixture(fixture_wrong_version versioned_plugin.cpp
  FIXTURE_ABI=${THICKET_PLUGIN_ABI} FIXTURE_VERSION="999.0.0")
# A newer patch release of the same major.minor keeps the plugin interface: it must load.
thicket_add_plugin_fixture(fixture_other_patch versioned_plugin.cpp
  FIXTURE_ABI=${THICKET_PLUGIN_ABI}
  FIXTURE_VERSION="${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}.99")
thicket_add_plugin_fixture(fixture_no_register incomplete_plugin.cpp)
thicket_add_plugin_fixture(fixture_not_a_plugin not_a_plugin.cpp)
thicket_add_plugin_fixture(fixture_unresolved unresolved_symbol.cpp)
