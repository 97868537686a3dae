# SPDX-License-Identifier: MIT
# sweepcircle_bench_refinement -- refine() beside CGAL's refine_Delaunay_mesh_2 and, given its
# executable, Triangle -p -q -a, on the same domain and bounds (see the source's header).
if(NOT CGAL_FOUND)
  message(STATUS "sweepcircle: bench/refinement needs CGAL; off")
  return()
endif()
if(NOT SWEEPCIRCLE_BUILD_TOOLS)
  message(STATUS "sweepcircle: bench/refinement needs the .poly reader of tools/ (SWEEPCIRCLE_BUILD_TOOLS); off")
  return()
endif()
add_executable(sweepcircle_bench_refinement bench_refinement.cpp)
target_link_libraries(sweepcircle_bench_refinement PRIVATE sweepcircle_warnings
  sweepcircle::triangulation sweepcircle_io sweepcircle_point_sets CGAL::CGAL)
