# Install and export rules of the core library, so a C++ project links it with
#   find_package(ricciquad REQUIRED)  target_link_libraries(app PRIVATE ricciquad::core)
# (docs/design.md §1). Only the core is installed: the pictures and the viewer serve the CLI.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(ricciquad_core PROPERTIES EXPORT_NAME core)
install(TARGETS ricciquad_core EXPORT ricciquadTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT core)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/ricciquad DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT core
        PATTERN render EXCLUDE PATTERN viewer EXCLUDE)
install(EXPORT ricciquadTargets NAMESPACE ricciquad:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ricciquad
        COMPONENT core)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/ricciquadConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/ricciquadConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ricciquad)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/ricciquadConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/ricciquadConfig.cmake ${CMAKE_BINARY_DIR}/ricciquadConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ricciquad COMPONENT core)
