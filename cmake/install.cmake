# cmake --install: the public headers (include/whirl/), the libraries, and the CMake package
# (whirlConfig.cmake, whirlConfigVersion.cmake, whirlTargets.cmake exporting whirl::whirl).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(WHIRL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/whirl)
install(DIRECTORY include/whirl DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS whirl_api whirl_core whirl_stability whirl_transient whirl_suitesparse
  EXPORT whirlTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS whirl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT whirlTargets NAMESPACE whirl:: DESTINATION ${WHIRL_CMAKE_DIR})
configure_package_config_file(cmake/whirlConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/whirlConfig.cmake INSTALL_DESTINATION ${WHIRL_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/whirlConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/whirlConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/whirlConfigVersion.cmake cmake/whirl_suitesparse.cmake
  DESTINATION ${WHIRL_CMAKE_DIR})
