# `cmake --install` installs the CLI, the model library, its headers and a CMake package, so that
# another project can `find_package(wetdem)` and link `wetdem::model`.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS wetdem_model EXPORT wetdemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The public headers under include/wetdem/<component>/; the scene parser's TOML reader is private (it alone
# includes toml++, which the package does not require).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/model/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/wetdem
        FILES_MATCHING PATTERN "*.hpp" PATTERN "section_reader.hpp" EXCLUDE)
set_target_properties(wetdem PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# The cases and references, so that an installed `wetdem verify` runs without the source tree.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/cases ${PROJECT_SOURCE_DIR}/reference DESTINATION ${CMAKE_INSTALL_DATADIR}/wetdem)
install(TARGETS wetdem RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT wetdemTargets NAMESPACE wetdem:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wetdem)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/wetdemConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/wetdemConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wetdem)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/wetdemConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/wetdemConfig.cmake ${PROJECT_BINARY_DIR}/wetdemConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/wetdem)
