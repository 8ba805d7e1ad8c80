# Optional MuJoCo (Debian 12: libmujoco-dev 2.2.2) for the MuJoCo row of physics_benchmark.
#
# GRASP_WITH_MUJOCO: AUTO (default) uses MuJoCo when its header and library are found, ON requires
# it, OFF never uses it. Defines the imported target grasp::mujoco and GRASP_HAVE_MUJOCO.
#
# Debian's mujocoConfig.cmake names /usr/include/libqhull_r/ as an include directory of
# mujoco::mujoco, which that package does not install (CMake then rejects the target), so the
# header and library are looked up directly.
set(GRASP_WITH_MUJOCO AUTO CACHE STRING "Build the MuJoCo benchmark row: AUTO, ON or OFF")
set_property(CACHE GRASP_WITH_MUJOCO PROPERTY STRINGS AUTO ON OFF)

set(GRASP_HAVE_MUJOCO OFF)
if(NOT GRASP_WITH_MUJOCO STREQUAL "OFF")
  find_path(GRASP_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  find_library(GRASP_MUJOCO_LIBRARY mujoco)
  if(GRASP_MUJOCO_INCLUDE_DIR AND GRASP_MUJOCO_LIBRARY)
    file(STRINGS ${GRASP_MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h _mj_version
         REGEX "#define mjVERSION_HEADER [0-9]+")
    string(REGEX REPLACE ".* ([0-9]+)$" "\\1" _mj_version "${_mj_version}")
    if(_mj_version GREATER_EQUAL 220)
      add_library(grasp::mujoco UNKNOWN IMPORTED)
      set_target_properties(grasp::mujoco PROPERTIES
        IMPORTED_LOCATION ${GRASP_MUJOCO_LIBRARY}
        INTERFACE_INCLUDE_DIRECTORIES ${GRASP_MUJOCO_INCLUDE_DIR})
      set(GRASP_HAVE_MUJOCO ON)
      message(STATUS "MuJoCo ${_mj_version} found: physics_benchmark gets BM_MuJoCoHandOnBox")
    else()
      message(STATUS "MuJoCo header version ${_mj_version} is older than 2.2.0: not used")
    endif()
  endif()
  if(GRASP_WITH_MUJOCO STREQUAL "ON" AND NOT GRASP_HAVE_MUJOCO)
    message(FATAL_ERROR "GRASP_WITH_MUJOCO=ON but MuJoCo >= 2.2 was not found "
                        "(Debian: apt-get install libmujoco-dev)")
  endif()
endif()
