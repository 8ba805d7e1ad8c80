# libFuzzer harnesses (clang only; GRASP_BUILD_FUZZERS=ON, see fuzz/README.md).
# cmake/GraspSanitizers.cmake compiles the whole project with -fsanitize=fuzzer-no-link and
# address,undefined; here each harness is linked with -fsanitize=fuzzer (libFuzzer's main).
add_custom_target(grasp_fuzzers)

# grasp_add_fuzzer(<name> LIBS <targets...>): fuzz/<name>.cc -> <build>/fuzz/<name>.
function(grasp_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  grasp_set_warnings(${name})
  add_dependencies(grasp_fuzzers ${name})
endfunction()

grasp_add_fuzzer(stability_model_fuzzer LIBS grasp::grasp)
grasp_add_fuzzer(tactile_predictor_fuzzer LIBS grasp::grasp)
grasp_add_fuzzer(tactile_reading_fuzzer LIBS grasp::grasp)
# Regenerates fuzz/corpus/ from the project's own writers (not a fuzzer: a plain program; the
# PNG seeds need grasp::sim).
add_executable(grasp_write_seed_corpus write_seed_corpus.cc)
target_include_directories(grasp_write_seed_corpus PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(grasp_write_seed_corpus PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
grasp_set_warnings(grasp_write_seed_corpus)

if(GRASP_BUILD_SIM)
  # The sim harnesses link grasp_sim_fuzz: the simulator files they reach (sim/CMakeLists.txt).
  # The trial-results harness reads trial files into records and summarises them: it needs the
  # batch, records and summary areas of experiments/ (and nothing of the program: no CLI11, no
  # pipeline). It compiles those areas' own sources against grasp_sim_fuzz, since the areas'
  # libraries link the whole of grasp::sim.
  grasp_add_fuzzer(trial_results_fuzzer LIBS grasp_sim_fuzz)
  foreach(area batch records summary)
    get_target_property(_area_sources grasp_experiments_${area} SOURCES)
    target_sources(trial_results_fuzzer PRIVATE ${_area_sources})
  endforeach()
  target_include_directories(trial_results_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/experiments/src)
  grasp_add_fuzzer(camera_config_fuzzer LIBS grasp_sim_fuzz)
  grasp_add_fuzzer(png_fuzzer LIBS grasp_sim_fuzz)
  grasp_add_fuzzer(urdf_fuzzer LIBS grasp_sim_fuzz)
  grasp_add_fuzzer(ycb_manifest_fuzzer LIBS grasp_sim_fuzz)
  target_link_libraries(grasp_write_seed_corpus PRIVATE grasp::sim)
  target_compile_definitions(grasp_write_seed_corpus PRIVATE GRASP_CORPUS_WITH_SIM=1)
else()
  target_link_libraries(grasp_write_seed_corpus PRIVATE grasp::grasp)
  target_compile_definitions(grasp_write_seed_corpus PRIVATE GRASP_CORPUS_WITH_SIM=0)
endif()
