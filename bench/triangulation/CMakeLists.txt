# SPDX-License-Identifier: MIT
# sweepcircle_bench_triangulation -- Google Benchmark: sweepcircle (AdaptiveKernel) against CGAL's
# Delaunay_triangulation_2<Epick> (range insertion) on the same points, ns/point and the ratio.
set(_inc "${PROJECT_SOURCE_DIR}/triangulation/include/sweepcircle")
if(NOT CGAL_FOUND OR NOT EXISTS "${_inc}/triangulation.h")
  message(STATUS "sweepcircle: bench/triangulation needs CGAL and <sweepcircle/triangulation.h>; off")
  return()
endif()
add_executable(sweepcircle_bench_triangulation bench_triangulation.cpp)
target_link_libraries(sweepcircle_bench_triangulation PRIVATE sweepcircle_warnings
  sweepcircle::triangulation sweepcircle_point_sets CGAL::CGAL benchmark::benchmark)
if(EXISTS "${_inc}/verify_impl.h")
  target_compile_definitions(sweepcircle_bench_triangulation PRIVATE SWEEPCIRCLE_BENCH_HAVE_VERIFY=1)
endif()
