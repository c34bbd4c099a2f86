# thicket::observers: the built-in observers (rheology, coordination, ...).
file(GLOB THICKET_OBSERVERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(thicket_observers ${THICKET_OBSERVERS_SOURCES})
add_library(thicket::observers ALIAS thicket_observers)
set_target_properties(thicket_observers PROPERTIES EXPORT_NAME observers OUTPUT_NAME thicket_observers)
target_include_directories(thicket_observers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(thicket_observers PUBLIC thicket::framework thicket::graphs PRIVATE thicket_warnings)
