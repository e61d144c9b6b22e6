include(CMakePackageConfigHelpers)

get_property(_hybridcat_modules GLOBAL PROPERTY HYBRIDCAT_MODULES)
list(TRANSFORM _hybridcat_modules PREPEND hybridcat_)
install(TARGETS hybridcat ${_hybridcat_modules}
        EXPORT hybridcatTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hybridcat
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.h")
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
