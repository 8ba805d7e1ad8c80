# Sanitizer builds of the whole project.
#
#   GRASP_SANITIZE   comma-separated -fsanitize= list, e.g. "address,undefined" (empty: off).
#                    Every target (libraries, tests, programs) is compiled and linked with it,
#                    plus -fno-sanitize-recover=undefined so that a UBSan report fails the run
#                    instead of printing and carrying on. Works with gcc and clang.
#   GRASP_BUILD_FUZZERS (top-level option) additionally compiles everything with
#                    -fsanitize=fuzzer-no-link (clang only) so that libFuzzer sees the coverage
#                    of the project's own code; fuzz/CMakeLists.txt links the harnesses.
#
# Must be included before the first add_subdirectory so the flags reach every target.
set(GRASP_SANITIZE "" CACHE STRING
  "Sanitizers for the whole build, e.g. address,undefined (empty: none)")

if(GRASP_BUILD_FUZZERS AND NOT GRASP_SANITIZE)
  set(GRASP_SANITIZE "address,undefined")  # the fuzzers always run under ASan + UBSan
endif()

if(GRASP_SANITIZE)
  string(REPLACE " " "" _grasp_sanitize "${GRASP_SANITIZE}")
  set(_grasp_sanitize_flags -fsanitize=${_grasp_sanitize} -fno-omit-frame-pointer)
  if(_grasp_sanitize MATCHES "undefined")
    list(APPEND _grasp_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  add_compile_options(${_grasp_sanitize_flags})
  add_link_options(${_grasp_sanitize_flags})
  message(STATUS "grasp: sanitizers on: ${_grasp_sanitize_flags}")
endif()

if(GRASP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRASP_BUILD_FUZZERS needs clang (libFuzzer); configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang "
                        "(fuzz/run_fuzzers.sh does)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
