# Issue 15: `cmake --install` puts the `tents` program, the public headers (include/tents),
# the static libraries and a CMake package (lib/cmake/tents) under the prefix. The
# install(TARGETS ...) rules sit beside each library; this file writes the package.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(TENTS_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tents)
set(TENTS_BOOST_MIN 1.74)
find_package(TBB CONFIG QUIET)  # as verify/certify does: its targets are directory-scoped
if(TBB_FOUND)
  set(TENTS_CERTIFY_USES_TBB ON)
else()
  set(TENTS_CERTIFY_USES_TBB OFF)
endif()

install(DIRECTORY ${PROJECT_SOURCE_DIR}/kernel/include/tents
                  ${PROJECT_SOURCE_DIR}/meshes/include/tents
                  ${PROJECT_SOURCE_DIR}/verify/certify/include/tents
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT devel FILES_MATCHING PATTERN "*.hpp")

install(EXPORT tentsTargets NAMESPACE tents:: DESTINATION ${TENTS_CMAKE_INSTALL_DIR}
        COMPONENT devel)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/tentsConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/tentsConfig.cmake
                              INSTALL_DESTINATION ${TENTS_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/tentsConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/tentsConfig.cmake
              ${PROJECT_BINARY_DIR}/cmake/tentsConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/FindGMP.cmake
        DESTINATION ${TENTS_CMAKE_INSTALL_DIR} COMPONENT devel)
