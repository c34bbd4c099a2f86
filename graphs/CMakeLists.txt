# thicket::graphs: the contact network as a Boost Graph, its analyses and exports.
file(GLOB THICKET_GRAPHS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(thicket_graphs ${THICKET_GRAPHS_SOURCES})
add_library(thicket::graphs ALIAS thicket_graphs)
set_target_properties(thicket_graphs PROPERTIES EXPORT_NAME graphs OUTPUT_NAME thicket_graphs)
target_include_directories(thicket_graphs PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(thicket_graphs PUBLIC thicket::framework Boost::headers PRIVATE thicket_warnings)
