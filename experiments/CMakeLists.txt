# The `grasp` program: one command with subcommands (trial, reproduce, ...), built from one small
# library per area of experiments/src (docs/architecture.md). Dependencies point one way:
#
#   batch    keys, JSONL logs, shards, the runner, progress: nothing of grasping
#   records  every file the pipeline writes and reads back, as typed records
#   trials   one trial of each stage, on a narrow TrialSetup
#   summary  the summary of a run folder (records + batch; never pipeline)
#   pipeline the reproduction's context, configs and stages (trials + records + batch)
#   cli      one file per subcommand, and main.cc
#
# tests/lint/experiment_areas.sh checks that no area includes a header of an area above it.
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)

# grasp_experiments_area(<area> DEPS <targets...>): experiments/src/<area>/*.cc as the static
# library grasp_experiments_<area> (alias grasp::experiments_<area>); headers are included as
# "<area>/<name>.h".
function(grasp_experiments_area area)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.cc)
  list(REMOVE_ITEM _sources ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/main.cc)
  set(_target grasp_experiments_${area})
  add_library(${_target} STATIC ${_sources})
  add_library(grasp::experiments_${area} ALIAS ${_target})
  target_include_directories(${_target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${_target} PUBLIC ${ARG_DEPS})
  grasp_set_warnings(${_target})
endfunction()

grasp_experiments_area(batch DEPS grasp::grasp Threads::Threads)
grasp_experiments_area(records DEPS grasp::sim grasp::grasp)
grasp_experiments_area(trials DEPS grasp::experiments_records grasp::experiments_batch grasp::sim
                       grasp::grasp)
grasp_experiments_area(summary DEPS grasp::experiments_records grasp::experiments_batch grasp::sim
                       grasp::grasp)
grasp_experiments_area(pipeline DEPS grasp::experiments_trials grasp::experiments_records
                       grasp::experiments_batch grasp::sim grasp::grasp yaml-cpp)
grasp_experiments_area(cli DEPS grasp::experiments_pipeline grasp::experiments_summary
                       grasp::experiments_trials grasp::experiments_records
                       grasp::experiments_batch CLI11::CLI11)

# Every area, for the tests of tests/experiments.
add_library(grasp_experiments INTERFACE)
target_link_libraries(grasp_experiments INTERFACE grasp::experiments_cli)

add_executable(grasp_cli src/cli/main.cc)
set_target_properties(grasp_cli PROPERTIES OUTPUT_NAME grasp)
target_link_libraries(grasp_cli PRIVATE grasp::experiments_cli)
grasp_set_warnings(grasp_cli)
