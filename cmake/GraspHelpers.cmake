# Project-wide helpers: warning flags and test registration.

# grasp_set_warnings(<target>): the project's warning set; errors when GRASP_WERROR is on.
function(grasp_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference)
  if(GRASP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# grasp_add_test(NAME <name> SOURCES <files...> LIBS <targets...> LABEL <unit|sim|regression>
#                [TIMEOUT <seconds>])
# One GoogleTest executable, its cases discovered into ctest with the given label.
function(grasp_add_test)
  cmake_parse_arguments(ARG "" "NAME;LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LIBS} grasp_test_utilities GTest::gtest_main)
  set_target_properties(${ARG_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  grasp_set_warnings(${ARG_NAME})
  gtest_discover_tests(${ARG_NAME}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()
