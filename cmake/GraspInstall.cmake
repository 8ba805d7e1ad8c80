# Installation and the package config, so that another project can find_package(grasp).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(_grasp_targets grasp)
if(GRASP_BUILD_SIM)
  list(APPEND _grasp_targets grasp_sim)
endif()
install(TARGETS ${_grasp_targets} EXPORT graspTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/libgrasp/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(GRASP_BUILD_SIM)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/sim/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS grasp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} OPTIONAL)
endif()
install(EXPORT graspTargets NAMESPACE grasp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grasp)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/graspConfig.cmake.in
  ${PROJECT_BINARY_DIR}/graspConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grasp)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/graspConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/graspConfig.cmake ${PROJECT_BINARY_DIR}/graspConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/grasp)
