# thicket::physics: the DEM of dense suspensions (packing, Lees-Edwards box, force terms, integrator).
file(GLOB THICKET_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(thicket_physics ${THICKET_PHYSICS_SOURCES})
add_library(thicket::physics ALIAS thicket_physics)
set_target_properties(thicket_physics PROPERTIES EXPORT_NAME physics OUTPUT_NAME thicket_physics)
target_include_directories(thicket_physics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(thicket_physics PUBLIC thicket::framework PRIVATE thicket_warnings OpenMP::OpenMP_CXX)
