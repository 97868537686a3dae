# SPDX-License-Identifier: MIT
# sweepcircle_point_sets -- the paper's distributions and the degenerate families, shared by the
# command-line generator, the tests, the benchmarks and the fuzzers (internal, not installed).
# Added by the top-level CMakeLists.txt, not by tools/: the tests, the benchmarks and the fuzzers
# use it also when the program is not built.
add_library(sweepcircle_point_sets INTERFACE)
target_include_directories(sweepcircle_point_sets INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sweepcircle_point_sets INTERFACE sweepcircle::kernel)
