# SPDX-License-Identifier: MIT
# sweepcircle_bench_triangulation -- Google Benchmark: sweepcircle (AdaptiveKernel) against CGAL's
# Delaunay_triangulation_2<Epick> (range insertion) on the same points, ns/point and the ratio.
if(NOT CGAL_FOUND)
  message(STATUS "sweepcircle: CGAL not found, bench/triangulation is off")
  return()
endif()
add_executable(sweepcircle_bench_triangulation bench_triangulation.cpp)
target_link_libraries(sweepcircle_bench_triangulation PRIVATE sweepcircle_warnings
  sweepcircle::triangulation sweepcircle_point_sets CGAL::CGAL benchmark::benchmark)
