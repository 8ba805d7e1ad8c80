# graspbench: the Python module (pybind11) over grasp::sim and the trial code of experiments/src
# (docs/python.md). Built into <build>/python/ (so `cd build/python && python3 -c "import
# graspbench"` works) and installed into GRASP_PYTHON_INSTALL_DIR under the install prefix.
#
# The interpreter is Debian's /usr/bin/python3 (python3-dev, python3-numpy and pybind11-dev are
# its packages) unless Python_EXECUTABLE says otherwise: a python3 earlier on PATH (pyenv, a
# virtualenv) may lack numpy or have other headers.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the graspbench module is for")
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "graspbench (python/) needs Python 3 with its headers and pybind11: "
          "`./dev setup` installs python3-dev, python3-numpy and pybind11-dev; "
          "-DGRASP_BUILD_PYTHON=OFF builds without the module")
endif()
# For tests/CMakeLists.txt's python_graspbench (Python_EXECUTABLE is this folder's only).
set(GRASP_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The Python of graspbench")

# NO_EXTRAS: no -flto or stripping (the module links the project's static libraries as they are);
# symbols hidden by hand instead.
pybind11_add_module(graspbench MODULE NO_EXTRAS graspbench.cc)
target_link_libraries(graspbench PRIVATE grasp::experiments_pipeline grasp::sim grasp::grasp)
set_target_properties(graspbench PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
# The project's warnings; pybind11's and Python's headers come in through imported targets, so
# they are system headers and their own warnings do not count.
grasp_set_warnings(graspbench)

set(GRASP_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where cmake --install puts graspbench (relative: under the install prefix)")
install(TARGETS graspbench LIBRARY DESTINATION ${GRASP_PYTHON_INSTALL_DIR})
