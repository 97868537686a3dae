# SPDX-License-Identifier: MIT
# The Python package `sweepcircle` (pybind11 extension + pure-Python front), its install rules
# and its pytest suite under ctest.
#
# The interpreter: Debian's NumPy, SciPy and pybind11-dev belong to /usr/bin/python3, and on
# these machines another python3 may come first on PATH, so that one is the default; pass
# -DPython_EXECUTABLE=... to build for another interpreter.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
set(_sweepcircle_python_help "install them with scripts/setup.sh, or configure with -DSWEEPCIRCLE_BUILD_PYTHON=OFF")
find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python_Interpreter_FOUND OR NOT Python_Development.Module_FOUND OR NOT Python_NumPy_FOUND)
  message(FATAL_ERROR "SWEEPCIRCLE_BUILD_PYTHON is ON but Python 3 with its headers and NumPy was "
    "not found for '${Python_EXECUTABLE}' (Debian: python3-dev python3-numpy); ${_sweepcircle_python_help}")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "SWEEPCIRCLE_BUILD_PYTHON is ON but pybind11 was not found (Debian: pybind11-dev); "
    "${_sweepcircle_python_help}")
endif()
message(STATUS "sweepcircle: Python module for ${Python_EXECUTABLE} (${Python_VERSION}, NumPy "
  "${Python_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")

# The package in the build tree is build/python/sweepcircle/ (the extension beside the Python
# files), so PYTHONPATH=build/python imports it.
set(_pkg "${CMAKE_CURRENT_BINARY_DIR}/sweepcircle")
pybind11_add_module(sweepcircle_python MODULE src/module.cpp)
target_link_libraries(sweepcircle_python PRIVATE sweepcircle::triangulation sweepcircle_warnings)
set_target_properties(sweepcircle_python PROPERTIES
  OUTPUT_NAME _sweepcircle
  LIBRARY_OUTPUT_DIRECTORY "${_pkg}")
configure_file(sweepcircle/__init__.py "${_pkg}/__init__.py" @ONLY)

if(SWEEPCIRCLE_INSTALL)
  set(SWEEPCIRCLE_INSTALL_PYTHONDIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where the sweepcircle Python package is installed (relative to the prefix, or absolute)")
  install(TARGETS sweepcircle_python LIBRARY DESTINATION "${SWEEPCIRCLE_INSTALL_PYTHONDIR}/sweepcircle"
          COMPONENT sweepcircle_python)
  install(FILES "${_pkg}/__init__.py" DESTINATION "${SWEEPCIRCLE_INSTALL_PYTHONDIR}/sweepcircle"
          COMPONENT sweepcircle_python)
endif()

# The C++ baseline of bench/benchmark.py (not built by default: `--target sweepcircle_python_orient2d_loop`).
add_executable(sweepcircle_python_orient2d_loop EXCLUDE_FROM_ALL bench/orient2d_loop.cpp)
target_link_libraries(sweepcircle_python_orient2d_loop PRIVATE sweepcircle::kernel sweepcircle_warnings)

if(NOT SWEEPCIRCLE_BUILD_TESTS)
  return()
endif()
# The suite's own needs: missing ones are a configure error, never a silent skip.
foreach(_module pytest hypothesis scipy matplotlib)
  execute_process(COMMAND "${Python_EXECUTABLE}" -c "import ${_module}" RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "The Python tests need the module '${_module}' for ${Python_EXECUTABLE} "
      "(Debian: python3-${_module}); ${_sweepcircle_python_help} or -DSWEEPCIRCLE_BUILD_TESTS=OFF")
  endif()
endforeach()

set(_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "PYTHONDONTWRITEBYTECODE=1"
         "SWEEPCIRCLE_FIXTURES=${SWEEPCIRCLE_FIXTURES_DIR}" "MPLBACKEND=Agg")
# One ctest per test file; pytest exits non-zero on a failure and with 5 when nothing is
# collected, and conftest.py turns a skipped test into a failure.
file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py")
foreach(_file ${_tests})
  get_filename_component(_name "${_file}" NAME_WE)
  set(_test_env ${_env})
  if(_name STREQUAL "test_constrained_cli")
    # Against the C++ program (tools/, built when SWEEPCIRCLE_BUILD_TOOLS): without it, no test.
    if(NOT TARGET sweepcircle)
      continue()
    endif()
    list(APPEND _test_env "SWEEPCIRCLE_CLI=$<TARGET_FILE:sweepcircle>")
  endif()
  add_test(NAME python_${_name}
    COMMAND "${Python_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${_file}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python_${_name} PROPERTIES ENVIRONMENT "${_test_env}" LABELS python TIMEOUT 600)
endforeach()
add_test(NAME python_pytest_reports_failures
  COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/tests/check_runner.py")
set_tests_properties(python_pytest_reports_failures PROPERTIES ENVIRONMENT "${_env}" LABELS python)
# The example runs against the installed package (or the build tree's without install rules).
set(_example "${PROJECT_SOURCE_DIR}/examples/python/triangulate_and_plot.py")
if(SWEEPCIRCLE_INSTALL)
  set(_example_test python_install_prefix)
  add_test(NAME ${_example_test}
    COMMAND "${Python_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/tests/check_install.py"
            "${CMAKE_COMMAND}" "${PROJECT_BINARY_DIR}" "${SWEEPCIRCLE_INSTALL_PYTHONDIR}" "${_example}")
else()
  set(_example_test python_example_plot)
  add_test(NAME ${_example_test}
    COMMAND "${Python_EXECUTABLE}" "${_example}" --output "${CMAKE_CURRENT_BINARY_DIR}/example.png")
endif()
set_tests_properties(${_example_test} PROPERTIES ENVIRONMENT "${_env}" LABELS python TIMEOUT 600)
