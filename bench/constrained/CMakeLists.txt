# SPDX-License-Identifier: MIT
# sweepcircle_bench_constrained -- triangulate_constrained beside CGAL's constrained Delaunay
# triangulation on the same input, one process (see the source's header for the inputs).
# Optionally beside artem-ogre/CDT too (MPL-2.0, header-only; for comparison only, never part of
# this project): point SWEEPCIRCLE_CDT_INCLUDE_DIR at a checkout's CDT/include directory (the one
# holding CDT.h). Empty (the default): no CDT column, the build is unchanged.
set(SWEEPCIRCLE_CDT_INCLUDE_DIR "" CACHE PATH
    "artem-ogre/CDT's include directory (holding CDT.h) for a CDT column in sweepcircle_bench_constrained; empty: none")
add_executable(sweepcircle_bench_constrained bench_constrained.cpp)
target_link_libraries(sweepcircle_bench_constrained PRIVATE sweepcircle_warnings sweepcircle::triangulation)
if(CGAL_FOUND)
  target_link_libraries(sweepcircle_bench_constrained PRIVATE CGAL::CGAL)
  target_compile_definitions(sweepcircle_bench_constrained PRIVATE SWEEPCIRCLE_HAVE_CGAL=1)
endif()
if(SWEEPCIRCLE_CDT_INCLUDE_DIR)
  if(NOT EXISTS "${SWEEPCIRCLE_CDT_INCLUDE_DIR}/CDT.h")
    message(FATAL_ERROR "SWEEPCIRCLE_CDT_INCLUDE_DIR=${SWEEPCIRCLE_CDT_INCLUDE_DIR} has no CDT.h "
                        "(give the CDT/include directory of an artem-ogre/CDT checkout)")
  endif()
  message(STATUS "sweepcircle_bench_constrained: with artem-ogre/CDT from ${SWEEPCIRCLE_CDT_INCLUDE_DIR}")
  # SYSTEM: its headers' warnings are not ours (-Werror).
  target_include_directories(sweepcircle_bench_constrained SYSTEM PRIVATE "${SWEEPCIRCLE_CDT_INCLUDE_DIR}")
  target_compile_definitions(sweepcircle_bench_constrained PRIVATE SWEEPCIRCLE_HAVE_ARTEM_CDT=1)
endif()
