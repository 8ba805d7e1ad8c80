cmake_minimum_required(VERSION 3.22)
project(grasp VERSION 0.1.0 LANGUAGES C CXX
  DESCRIPTION "Physics-simulated testbed for tactile grasp adaption")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASP_BUILD_SIM "Build the Bullet simulator (grasp::sim) and the grasp program" ON)
option(GRASP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(GRASP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(GRASP_WERROR "Treat compiler warnings as errors" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GraspHelpers)

add_subdirectory(libgrasp)
if(GRASP_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(experiments)
endif()
if(GRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(GraspInstall)
