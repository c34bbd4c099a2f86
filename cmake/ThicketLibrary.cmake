# One library per top-level folder: thicket_add_library(<folder> PUBLIC <deps> PRIVATE <deps>)
# builds thicket_<folder> (alias thicket::<folder>) from <folder>/src/*.cpp with the public
# headers of <folder>/include, warnings on, installable under the export name <folder>.
function(thicket_add_library name)
  cmake_parse_arguments(arg "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  set(target thicket_${name})
  add_library(${target} ${sources})
  add_library(thicket::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC} PRIVATE thicket_warnings ${arg_PRIVATE})
endfunction()
