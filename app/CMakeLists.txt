# The command-line front end: a library of commands (tested directly) and a thin main.
file(GLOB THICKET_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER THICKET_APP_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(thicket_app ${THICKET_APP_SOURCES})
add_library(thicket::app ALIAS thicket_app)
set_target_properties(thicket_app PROPERTIES EXPORT_NAME app OUTPUT_NAME thicket_app)
target_include_directories(thicket_app PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# analysis is public: a sweep's table (sweep_table.hpp) is an analysis::CsvTable.
target_link_libraries(thicket_app
  PUBLIC thicket::framework thicket::physics thicket::observers thicket::analysis
  PRIVATE thicket_warnings Boost::program_options)

add_executable(thicket src/main.cpp)
target_link_libraries(thicket PRIVATE thicket_app thicket_warnings)
