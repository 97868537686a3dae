# SPDX-License-Identifier: MIT
# sweepcircle_bench_outlines -- outline and pole-less families beside CGAL (needs CGAL).
if(NOT CGAL_FOUND)
  message(STATUS "sweepcircle: bench/outlines needs CGAL; off")
  return()
endif()
add_executable(sweepcircle_bench_outlines outlines.cpp)
target_link_libraries(sweepcircle_bench_outlines PRIVATE sweepcircle_warnings
  sweepcircle::triangulation sweepcircle_point_sets CGAL::CGAL sweepcircle_bench_support)
