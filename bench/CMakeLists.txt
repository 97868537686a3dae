# SPDX-License-Identifier: MIT
# Benchmarks (Google Benchmark and the paper-reproduction program); each part in its folder.
find_package(benchmark REQUIRED)
foreach(part kernel triangulation verify paper outlines constrained refinement io)
  add_subdirectory(${part})  # a missing part is a configure error, not a silent gap
endforeach()
