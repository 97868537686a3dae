# SPDX-License-Identifier: MIT
# sweepcircle_io_read_bench -- how fast the program's .node reader (tools/io) is against bare
# std::from_chars over the same bytes. Not built by default; needs the tools (sweepcircle_io).
if(NOT SWEEPCIRCLE_BUILD_TOOLS)
  message(STATUS "sweepcircle: bench/io needs the readers of tools/ (SWEEPCIRCLE_BUILD_TOOLS); off")
  return()
endif()
add_executable(sweepcircle_io_read_bench EXCLUDE_FROM_ALL read_node.cpp)
target_link_libraries(sweepcircle_io_read_bench PRIVATE sweepcircle_io sweepcircle_point_sets sweepcircle_warnings)
