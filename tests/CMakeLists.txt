# SPDX-License-Identifier: MIT
# The test suite: GoogleTest + RapidCheck under ctest.
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# sweepcircle_add_test(NAME SOURCES src... [LIBS lib...] [CGAL])
#   one GoogleTest executable, each test case registered with ctest.
function(sweepcircle_add_test name)
  cmake_parse_arguments(T "CGAL" "" "SOURCES;LIBS" ${ARGN})
  if(T_CGAL AND NOT CGAL_FOUND)
    return()
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE sweepcircle_warnings GTest::gtest_main rapidcheck_gtest rapidcheck ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  if(T_CGAL)
    target_link_libraries(${name} PRIVATE CGAL::CGAL)
    target_compile_definitions(${name} PRIVATE SWEEPCIRCLE_HAVE_CGAL=1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS unit)
endfunction()

add_subdirectory(kernel)
foreach(part triangulation tools threads constrained refinement licence)
  add_subdirectory(${part})  # a missing part is a configure error, not a silent gap
endforeach()
# The C API's unit tests live beside the C API.
if(SWEEPCIRCLE_BUILD_CAPI)
  add_subdirectory(${PROJECT_SOURCE_DIR}/capi/tests capi)
endif()

# Public headers compile as C++17 without warnings (-Wall -Wextra -Wpedantic -Werror), with
# every compiler found (g++ 12 and clang 14 on Debian 12).
set(_header_check_includes
  -I${PROJECT_SOURCE_DIR}/kernel/include -I${PROJECT_SOURCE_DIR}/triangulation/include)
# triangulate<Counting<K>>(points, n) is refused at compile time, naming the overload to use.
add_test(NAME triangulate_counting_by_value_refused
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only ${_header_check_includes}
          ${CMAKE_CURRENT_SOURCE_DIR}/support/counting_discarded.cpp)
set_tests_properties(triangulate_counting_by_value_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "would discard the counts" LABELS unit)

foreach(compiler g++ clang++)
  find_program(_hc_${compiler} ${compiler})
  if(_hc_${compiler})
    add_test(NAME public_headers_compile_cleanly_${compiler}
      COMMAND ${_hc_${compiler}} -std=c++17 -Wall -Wextra -Wpedantic -Werror -ffp-contract=off
              -fsyntax-only ${_header_check_includes} -x c++ ${CMAKE_CURRENT_SOURCE_DIR}/support/all_public_headers.cpp)
  endif()
endforeach()
