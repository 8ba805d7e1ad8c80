# Tests mirror the source tree: tests/grasp/<area>/*_test.cc (label unit, libgrasp only) and
# tests/sim/<area>/*_test.cc (label sim), tests/experiments/<area>/*_test.cc (label unit). One
# executable per area. Benchmarks in benchmarks/.
# Shell-driven: tests/cli (sim), tests/browser (browser), tests/cluster (cluster), tests/regression.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(grasp_test_utilities INTERFACE)
target_include_directories(grasp_test_utilities INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(grasp_test_utilities INTERFACE GTest::gtest)

function(_grasp_add_area_tests root label libs)
  file(GLOB _areas LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/${root}
    ${CMAKE_CURRENT_SOURCE_DIR}/${root}/*)
  foreach(area ${_areas})
    file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${root}/${area}/*_test.cc)
    if(_sources)
      grasp_add_test(NAME ${root}_${area}_tests SOURCES ${_sources} LIBS ${libs} LABEL ${label})
    endif()
  endforeach()
endfunction()

_grasp_add_area_tests(grasp unit grasp::grasp)

# lint_clang_format (label unit): every tracked C++ file is clean under .clang-format (skipped, 77,
# without clang-format or git).
add_test(NAME lint_clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/clang_format.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(lint_clang_format PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
# lint_experiment_areas (label unit): experiments/src's areas include one way.
add_test(NAME lint_experiment_areas COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lint/experiment_areas.sh
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(lint_experiment_areas PROPERTIES LABELS unit)
if(GRASP_BUILD_SIM)
  # sim's private headers (world/bullet_conversions.h, ...) are reachable from its tests.
  add_library(grasp_sim_internals INTERFACE)
  target_include_directories(grasp_sim_internals INTERFACE ${PROJECT_SOURCE_DIR}/sim/src)
  _grasp_add_area_tests(sim sim "grasp::sim;grasp::grasp;grasp_sim_internals")
  # tests/experiments/<area>/*_test.cc: the program's areas (experiments/src/<area>/), one
  # executable each.
  _grasp_add_area_tests(experiments unit grasp_experiments)
  # The shared small run (tests/cli/train_small_run.sh): `grasp reproduce` of
  # tests/cli/small_reproduce.yaml into <build>/test-fixtures/small_run, made once per ctest run
  # as the setup of the fixture small_run. The tests that need a trained run (kill_resume, sweep,
  # replay, ReportBrowser, cluster_reproduce_array) require it, get its folder as their second
  # argument, and resume copies of it instead of training the small config again.
  set(GRASP_SMALL_RUN ${PROJECT_BINARY_DIR}/test-fixtures/small_run)
  add_test(NAME small_run_train
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_small_run.sh
           $<TARGET_FILE:grasp_cli> ${GRASP_SMALL_RUN} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # Its COST is above its own time (about 95 s): four long tests wait for it, so it starts first.
  set_tests_properties(small_run_train PROPERTIES LABELS sim TIMEOUT 600 FIXTURES_SETUP small_run
                       COST 300)
  # tests/cli/*.sh: shell-driven tests of the `grasp` program (label sim). Each script gets the
  # program's path as its first argument (and those in _small_run_users the small run's folder as
  # its second) and runs from the source tree; exit 77 means skipped. lib.sh is what they share,
  # train_small_run.sh the fixture above.
  set(_small_run_users kill_resume replay sweep)
  file(GLOB _cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
  foreach(script ${_cli_tests})
    get_filename_component(name ${script} NAME_WE)
    if(name STREQUAL "lib" OR name STREQUAL "train_small_run")
      continue()
    endif()
    set(_args $<TARGET_FILE:grasp_cli>)
    if(name IN_LIST _small_run_users)
      list(APPEND _args ${GRASP_SMALL_RUN})
    endif()
    add_test(NAME cli_${name} COMMAND bash ${script} ${_args}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(cli_${name} PROPERTIES LABELS sim TIMEOUT 300 SKIP_RETURN_CODE 77)
    if(name IN_LIST _small_run_users)
      set_tests_properties(cli_${name} PROPERTIES FIXTURES_REQUIRED small_run)
    endif()
  endforeach()
  # Each kills or resumes real runs of the small config: room for a loaded machine.
  set_tests_properties(cli_kill_resume cli_replay cli_sweep PROPERTIES TIMEOUT 600)
  # COST (about the seconds each takes in CI) starts the long tests first, so that on a fresh
  # clone, which has no timings of an earlier run, `ctest -j` does not leave one of them for last.
  set_tests_properties(cli_replay PROPERTIES COST 30)
  set_tests_properties(cli_kill_resume PROPERTIES COST 40)
  set_tests_properties(cli_sweep PROPERTIES COST 40)
  # tests/python (label sim): graspbench's pytest suite against the module in <build>/python and
  # the grasp program (GRASP_CLI); GRASP_YCB_DIR is the caller's, as for every test.
  if(TARGET graspbench)
    add_test(NAME python_graspbench
             COMMAND ${GRASP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_graspbench PROPERTIES LABELS sim TIMEOUT 300 ENVIRONMENT
      "PYTHONPATH=$<TARGET_FILE_DIR:graspbench>;GRASP_CLI=$<TARGET_FILE:grasp_cli>;PYTHONDONTWRITEBYTECODE=1")
  endif()
  # tests/browser/report_browser.sh: the report of a real small run in headless Chromium
  # (label browser); skipped without Chromium.
  add_test(NAME ReportBrowser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_browser.sh
           $<TARGET_FILE:grasp_cli> ${GRASP_SMALL_RUN} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(ReportBrowser PROPERTIES LABELS browser TIMEOUT 600 SKIP_RETURN_CODE 77
                       COST 35 FIXTURES_REQUIRED small_run)
  # tests/cluster/reproduce_array.sh: experiments/slurm/reproduce_array.sh on a one-node Slurm
  # cluster started by the test (label cluster; needs root, skipped without slurm-wlm/munge).
  add_test(NAME cluster_reproduce_array
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/reproduce_array.sh
           $<TARGET_FILE:grasp_cli> ${GRASP_SMALL_RUN} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cluster_reproduce_array PROPERTIES LABELS cluster TIMEOUT 1800
                       SKIP_RETURN_CODE 77 COST 125 FIXTURES_REQUIRED small_run)
  # tests/regression/*.sh: the quick reproduction against its committed baseline (label
  # regression); see docs/regression.md.
  file(GLOB _regression_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/*.sh)
  foreach(script ${_regression_tests})
    get_filename_component(name ${script} NAME_WE)
    add_test(NAME regression_${name} COMMAND bash ${script} $<TARGET_FILE:grasp_cli>
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(regression_${name} PROPERTIES LABELS regression TIMEOUT 1200
                         SKIP_RETURN_CODE 77 COST 200)
  endforeach()
  # fuzz/*_fuzzer.cc (label fuzz): fuzz_build configures and builds every libFuzzer harness with
  # clang into <build>/fuzz-build (fuzz/run_fuzzers.sh), then fuzz_<name> runs each one for
  # GRASP_FUZZ_SECONDS on a copy of its committed seeds, after replaying fuzz/regressions/<name>/.
  # Any crash, sanitizer report, hang, out-of-memory or unclean rejection fails that test.
  set(GRASP_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzzer runs in the ctest label fuzz")
  set(_fuzz_env GRASP_FUZZ_BUILD_DIR=${PROJECT_BINARY_DIR}/fuzz-build)
  if(CMAKE_CXX_COMPILER_LAUNCHER)
    list(APPEND _fuzz_env GRASP_FUZZ_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
  endif()
  add_test(NAME fuzz_build COMMAND env ${_fuzz_env} GRASP_FUZZ_STEP=build
           bash ${PROJECT_SOURCE_DIR}/fuzz/run_fuzzers.sh)
  set_tests_properties(fuzz_build PROPERTIES LABELS fuzz TIMEOUT 3600 FIXTURES_SETUP fuzz_binaries
                       COST 600)
  file(GLOB _fuzzers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*_fuzzer.cc)
  foreach(source ${_fuzzers})
    get_filename_component(name ${source} NAME_WE)
    string(REGEX REPLACE "_fuzzer$" "" name ${name})
    add_test(NAME fuzz_${name} COMMAND env ${_fuzz_env} GRASP_FUZZ_STEP=run
             bash ${PROJECT_SOURCE_DIR}/fuzz/run_fuzzers.sh ${GRASP_FUZZ_SECONDS} ${name})
    math(EXPR _fuzz_timeout "${GRASP_FUZZ_SECONDS} + 120")
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${_fuzz_timeout}
                         FIXTURES_REQUIRED fuzz_binaries COST ${GRASP_FUZZ_SECONDS})
  endforeach()
endif()

if(GRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB _benchmarks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*_benchmark.cc)
  foreach(src ${_benchmarks})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE grasp::grasp benchmark::benchmark_main)
    if(GRASP_BUILD_SIM)
      target_link_libraries(${name} PRIVATE grasp::sim)
    endif()
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)
    grasp_set_warnings(${name})
  endforeach()
  # The MuJoCo row of physics_benchmark (BM_MuJoCoHandOnBox), when MuJoCo is found.
  include(GraspMujoco)
  if(GRASP_HAVE_MUJOCO AND GRASP_BUILD_SIM)
    target_sources(physics_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/mujoco_hand_scene.cc)
    target_link_libraries(physics_benchmark PRIVATE grasp::mujoco)
    target_compile_definitions(physics_benchmark PRIVATE GRASP_HAVE_MUJOCO=1)
  endif()
endif()
