# Installs the SDK so a third party can find_package(Furrow) and build a node plugin.
include(CMakePackageConfigHelpers)
set(FURROW_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Furrow)
install(EXPORT FurrowTargets NAMESPACE Furrow:: DESTINATION ${FURROW_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/FurrowConfig.cmake.in
  ${PROJECT_BINARY_DIR}/FurrowConfig.cmake INSTALL_DESTINATION ${FURROW_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/FurrowConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/FurrowConfig.cmake ${PROJECT_BINARY_DIR}/FurrowConfigVersion.cmake
        DESTINATION ${FURROW_CMAKE_DIR})
