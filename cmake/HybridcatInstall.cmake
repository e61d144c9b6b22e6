include(CMakePackageConfigHelpers)

install(TARGETS hybridcat
        EXPORT hybridcatTargets
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/generated/hybridcat/version.h"
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hybridcat)

set(_hybridcat_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/hybridcat)
install(EXPORT hybridcatTargets
        NAMESPACE hybridcat::
        DESTINATION ${_hybridcat_cmake_dir})

configure_package_config_file(cmake/hybridcatConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/hybridcatConfig.cmake"
  INSTALL_DESTINATION ${_hybridcat_cmake_dir})
# While the major version is 0, minor versions may break the API.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/hybridcatConfigVersion.cmake"
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/hybridcatConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/hybridcatConfigVersion.cmake"
        DESTINATION ${_hybridcat_cmake_dir})
