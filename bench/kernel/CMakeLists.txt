# SPDX-License-Identifier: MIT
# bench_predicates: ns per call of every predicate for each kernel, with CGAL Epick alongside
# when CGAL is found. Run: bench/kernel/run.sh (see bench/results/kernel.md).
add_executable(bench_predicates bench_predicates.cpp)
target_link_libraries(bench_predicates PRIVATE sweepcircle::kernel sweepcircle_warnings
                      benchmark::benchmark benchmark::benchmark_main)
if(CGAL_FOUND)
  # CGAL's usage requirements (-frounding-math) stay on bench_cgal.cpp: linked as an object
  # library whose CGAL dependency is private (propagated to the link line only).
  add_library(bench_predicates_cgal OBJECT bench_cgal.cpp)
  target_link_libraries(bench_predicates_cgal PRIVATE sweepcircle::kernel sweepcircle_warnings
                        CGAL::CGAL benchmark::benchmark)
  target_link_libraries(bench_predicates PRIVATE bench_predicates_cgal)
endif()
