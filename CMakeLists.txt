# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(sweepcircle VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact geometric predicates and a fast robust sweep-circle Delaunay triangulation")

# Options a host project wants off are off unless sweepcircle is the top-level project
# (PROJECT_IS_TOP_LEVEL, set by project() since CMake 3.21).
option(SWEEPCIRCLE_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(SWEEPCIRCLE_BUILD_TOOLS "Build the sweepcircle command-line program" ${PROJECT_IS_TOP_LEVEL})
option(SWEEPCIRCLE_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(SWEEPCIRCLE_FUZZ "Build the fuzz targets with clang's libFuzzer (-fsanitize=fuzzer)" OFF)
option(SWEEPCIRCLE_WERROR "Treat warnings as errors in the project's own targets" OFF)
option(SWEEPCIRCLE_USE_GMP "Use GMP as Boost.Multiprecision's backend when found" ON)

if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(SweepcircleDependencies)
include(SweepcircleWarnings)

add_subdirectory(kernel)
add_subdirectory(triangulation)
option(SWEEPCIRCLE_BUILD_CAPI "Build the C API library sweepcircle::c" ON)
if(SWEEPCIRCLE_BUILD_CAPI)
  add_subdirectory(capi)
endif()
include(SweepcircleInstall)
if(SWEEPCIRCLE_BUILD_TESTS OR SWEEPCIRCLE_BUILD_TOOLS OR SWEEPCIRCLE_BUILD_BENCH OR SWEEPCIRCLE_FUZZ)
  add_subdirectory(tools/point_sets)  # beside the program, also used without it
endif()
if(SWEEPCIRCLE_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
# The shared fixtures (point sets from delaunator's and CDT's test suites), read by the C++ and
# the Python tests; a missing folder fails them. Defined once, so a checkout elsewhere (a git
# worktree) can point at them.
set(SWEEPCIRCLE_FIXTURES_DIR "${PROJECT_SOURCE_DIR}/../shared/fixtures" CACHE PATH
    "The shared test fixtures folder (default: ../shared/fixtures beside the checkout)")
if(SWEEPCIRCLE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
# The Python package (python/): on by default when top-level, except in fuzzing builds (their
# sanitizer flags make an extension that cannot load into the interpreter); ON and pybind11 or
# NumPy missing is a configure error.
if(PROJECT_IS_TOP_LEVEL AND NOT SWEEPCIRCLE_FUZZ)
  set(_sweepcircle_python_default ON)
else()
  set(_sweepcircle_python_default OFF)
endif()
option(SWEEPCIRCLE_BUILD_PYTHON "Build the Python package (pybind11, NumPy)" ${_sweepcircle_python_default})
if(SWEEPCIRCLE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(SWEEPCIRCLE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SWEEPCIRCLE_FUZZ OR SWEEPCIRCLE_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
