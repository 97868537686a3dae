# SPDX-License-Identifier: MIT
# Quality mesh generation tests (issue 11): refine() on the constrained triangulation.
sweepcircle_add_test(refinement_test SOURCES refinement_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets)
target_include_directories(refinement_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/constrained)
# The CDT fixtures are read with the .poly reader of the command-line tools (sweepcircle_io).
if(TARGET sweepcircle_io)
  sweepcircle_add_test(refinement_fixtures_test SOURCES refinement_fixtures_test.cpp
    LIBS sweepcircle::triangulation sweepcircle_io)
  target_include_directories(refinement_fixtures_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/constrained)
  target_compile_definitions(refinement_fixtures_test PRIVATE
    SWEEPCIRCLE_FIXTURES_DIR="${SWEEPCIRCLE_FIXTURES_DIR}")
endif()
