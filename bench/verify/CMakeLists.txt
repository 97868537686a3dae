# SPDX-License-Identifier: MIT
# sweepcircle_bench_verify -- the exact verifier's cost beside triangulate()'s on the same points.
add_executable(sweepcircle_bench_verify bench_verify.cpp)
target_link_libraries(sweepcircle_bench_verify PRIVATE sweepcircle_warnings
  sweepcircle::triangulation sweepcircle_point_sets sweepcircle_bench_support)
