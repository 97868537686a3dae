# SPDX-License-Identifier: MIT
# sweepcircle_paper -- reproduces the paper's Section 4 (Tables 1-8, Figures 11-13, growth, peak
# memory) on this machine, side by side with CGAL. Run through bench/run.sh.
if(NOT CGAL_FOUND)
  message(STATUS "sweepcircle: CGAL not found, bench/paper is off")
  return()
endif()

# paper.cpp is main; the files by job are listed at its top.
add_executable(sweepcircle_paper paper.cpp config.cpp runner.cpp summary.cpp format.cpp
               sections.cpp time_tables.cpp count_tables.cpp figures.cpp)
target_link_libraries(sweepcircle_paper PRIVATE sweepcircle_warnings sweepcircle::triangulation
                      sweepcircle_point_sets CGAL::CGAL)
# The machine description names the flags the program was built with.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _cfg)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_cfg}}" _flags)
target_compile_definitions(sweepcircle_paper PRIVATE
  "SWEEPCIRCLE_BENCH_BUILD=\"${CMAKE_BUILD_TYPE}: ${_flags} -ffp-contract=off\"")
