# Installs thicket as a CMake package, so that observer plugins build out of tree with
#   find_package(thicket 0.1 REQUIRED)
#   target_link_libraries(myplugin PRIVATE thicket::framework)
# (docs/writing-an-observer.md; observers/examples/ is such a plugin).
include(CMakePackageConfigHelpers)

set(THICKET_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/thicket)

install(TARGETS thicket_framework thicket_physics thicket_graphs thicket_observers
        EXPORT thicketTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# (Their include directories are set with $<INSTALL_INTERFACE:include> in each folder.)

# The command line and its private library (no headers, not exported: plugins do not link it).
# The installed executable finds the libraries through its RPATH $ORIGIN/../lib.
install(TARGETS thicket thicket_app thicket_analysis
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

foreach(folder IN ITEMS framework physics graphs observers)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/include/thicket
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/framework/include/thicket/framework/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/thicket/framework)

install(EXPORT thicketTargets
        NAMESPACE thicket::
        FILE thicketTargets.cmake
        DESTINATION ${THICKET_INSTALL_CMAKEDIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/thicketConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/thicketConfig.cmake
                              INSTALL_DESTINATION ${THICKET_INSTALL_CMAKEDIR})
# A plugin is binary-compatible with the releases of one major.minor (plugin.hpp checks the
# same at load time), so find_package(thicket 0.1) accepts 0.1.x only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/thicketConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION}
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/thicketConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/thicketConfigVersion.cmake
        DESTINATION ${THICKET_INSTALL_CMAKEDIR})
