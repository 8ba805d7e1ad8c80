# The `grasp` program: one command with subcommands (trial, ...).
find_package(CLI11 REQUIRED)
file(GLOB _grasp_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_executable(grasp_cli ${_grasp_cli_sources})
set_target_properties(grasp_cli PROPERTIES OUTPUT_NAME grasp)
target_link_libraries(grasp_cli PRIVATE grasp::sim grasp::grasp CLI11::CLI11)
grasp_set_warnings(grasp_cli)
