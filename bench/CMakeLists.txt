# SPDX-License-Identifier: MIT
# Benchmarks (Google Benchmark and the paper-reproduction program); each part in its folder.
find_package(benchmark REQUIRED)
# What the in-process benchmarks share (support/in_process.h).
add_library(sweepcircle_bench_support INTERFACE)
target_include_directories(sweepcircle_bench_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/support")
foreach(part kernel triangulation verify paper outlines constrained refinement io)
  add_subdirectory(${part})  # a missing part is a configure error, not a silent gap
endforeach()
