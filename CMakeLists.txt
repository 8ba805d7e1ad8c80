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
option(GRASP_BUILD_PYTHON "Build the graspbench Python module (python/, needs GRASP_BUILD_SIM)" ON)
option(GRASP_WERROR "Treat compiler warnings as errors" OFF)
option(GRASP_BUILD_FUZZERS "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
# Unity builds: each target's sources are compiled GRASP_UNITY_BATCH_SIZE at a time as one
# translation unit, so the heavy headers (Eigen, nlohmann/json, gtest, Bullet, ...) are parsed
# and their templates compiled once per batch instead of once per file (docs/performance.md,
# "The build and CI"). Helpers in anonymous namespaces must therefore have names unique within
# their target. OFF compiles file by file (quicker rebuilds after touching one file).
option(GRASP_UNITY_BUILD "Compile each target's sources in batches (CMake unity build)" ON)
set(GRASP_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per unity batch when GRASP_UNITY_BUILD is on")
if(GRASP_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${GRASP_UNITY_BATCH_SIZE})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(GraspHelpers)
include(GraspSanitizers)

add_subdirectory(libgrasp)
if(GRASP_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(experiments)
  if(GRASP_BUILD_PYTHON)
    include(GNUInstallDirs)
    add_subdirectory(python)
  endif()
endif()
if(GRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

include(GraspInstall)
