# SPDX-License-Identifier: MIT
# The project's dependencies, found in one place.
#   Boost (headers: Multiprecision)  required by sweepcircle::kernel
#   GMP                              optional backend of Boost.Multiprecision (faster big numbers)
#   CGAL                             optional: CgalKernel adapter, differential tests, benchmarks
find_package(Boost 1.71 REQUIRED)

set(SWEEPCIRCLE_HAVE_GMP OFF)
if(SWEEPCIRCLE_USE_GMP)
  find_path(GMP_INCLUDE_DIR gmp.h)
  find_library(GMP_LIBRARY gmp)
  if(GMP_INCLUDE_DIR AND GMP_LIBRARY)
    set(SWEEPCIRCLE_HAVE_GMP ON)
    # The name sweepcircleConfig.cmake gives it too, so the exported targets (installed and
    # build tree) name the same target as this build.
    if(NOT TARGET sweepcircle::gmp)
      add_library(sweepcircle::gmp INTERFACE IMPORTED)
      set_target_properties(sweepcircle::gmp PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${GMP_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${GMP_LIBRARY}")
    endif()
  endif()
endif()
message(STATUS "sweepcircle: GMP backend ${SWEEPCIRCLE_HAVE_GMP}")

# Only the tests, benchmarks, program and fuzzers use CGAL; the library alone never looks for it
# (and then says nothing about it).
if(SWEEPCIRCLE_BUILD_TESTS OR SWEEPCIRCLE_BUILD_BENCH OR SWEEPCIRCLE_BUILD_TOOLS OR SWEEPCIRCLE_FUZZ)
  find_package(CGAL QUIET)
  if(CGAL_FOUND)
    message(STATUS "sweepcircle: CGAL ${CGAL_VERSION} found")
  else()
    message(STATUS "sweepcircle: CGAL not found; CGAL adapters, differential tests and benchmarks are off")
  endif()
endif()
