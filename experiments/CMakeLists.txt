# The `grasp` program: one command with subcommands (trial, reproduce, ...). Everything but
# main.cc goes into the grasp_experiments library so that tests can link it.
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
file(GLOB _experiment_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
list(REMOVE_ITEM _experiment_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cc)
add_library(grasp_experiments STATIC ${_experiment_sources})
target_include_directories(grasp_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(grasp_experiments PUBLIC grasp::sim grasp::grasp CLI11::CLI11 Threads::Threads yaml-cpp)
grasp_set_warnings(grasp_experiments)

add_executable(grasp_cli src/main.cc)
set_target_properties(grasp_cli PROPERTIES OUTPUT_NAME grasp)
target_link_libraries(grasp_cli PRIVATE grasp_experiments)
grasp_set_warnings(grasp_cli)
