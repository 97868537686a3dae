# SPDX-License-Identifier: MIT
# Constrained Delaunay triangulation tests (issue 10).
sweepcircle_add_test(constrained_test SOURCES constrained_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets)
if(TARGET sweepcircle_io)
  sweepcircle_add_test(constrained_fixtures_test SOURCES constrained_fixtures_test.cpp
    LIBS sweepcircle::triangulation sweepcircle_io sweepcircle_point_sets)
  target_compile_definitions(constrained_fixtures_test PRIVATE
    SWEEPCIRCLE_FIXTURES_DIR="${SWEEPCIRCLE_FIXTURES_DIR}")
endif()
sweepcircle_add_test(constrained_property_test SOURCES constrained_property_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets)
sweepcircle_add_test(constrained_cgal_test SOURCES constrained_cgal_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets CGAL)
if(TARGET sweepcircle_io)
  sweepcircle_add_test(constrained_io_test SOURCES constrained_io_test.cpp
    LIBS sweepcircle::triangulation sweepcircle_io)
  if(TARGET sweepcircle)
    target_compile_definitions(constrained_io_test PRIVATE SWEEPCIRCLE_CLI="$<TARGET_FILE:sweepcircle>")
    add_dependencies(constrained_io_test sweepcircle)
  endif()
endif()
if(TARGET sweepcircle_c)
  sweepcircle_add_test(constrained_capi_test SOURCES constrained_capi_test.cpp
    LIBS sweepcircle::c sweepcircle::triangulation)
  target_compile_definitions(constrained_capi_test PRIVATE
    SWEEPCIRCLE_CAPI_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/capi/include")
  # The C header on its own, strict C99.
  find_program(_constrained_gcc gcc)
  if(_constrained_gcc)
    add_test(NAME constrained_capi_header_is_c99
      COMMAND ${_constrained_gcc} -std=c99 -Wall -Wextra -Wpedantic -Werror -fsyntax-only
              -I${PROJECT_SOURCE_DIR}/capi/include -x c ${PROJECT_SOURCE_DIR}/capi/include/sweepcircle/sweepcircle_constrained.h)
  endif()
endif()
