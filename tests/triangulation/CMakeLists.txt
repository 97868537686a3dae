# SPDX-License-Identifier: MIT
# Triangulation tests. One sweepcircle_add_test() per test file.
sweepcircle_add_test(verify_test SOURCES verify_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets CGAL)
sweepcircle_add_test(sweep_test SOURCES sweep_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets CGAL)
sweepcircle_add_test(differential_cgal_test SOURCES differential_cgal_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets CGAL)
# The fixtures live beside the source tree (CI has them); the test fails when the folder is missing.
if(TARGET sweepcircle_io)
  sweepcircle_add_test(fixtures_test SOURCES fixtures_test.cpp
    LIBS sweepcircle::triangulation sweepcircle_io sweepcircle_point_sets CGAL)
  if(TARGET fixtures_test)
    target_compile_definitions(fixtures_test PRIVATE
      SWEEPCIRCLE_FIXTURES_DIR="${SWEEPCIRCLE_FIXTURES_DIR}")
  endif()
endif()
sweepcircle_add_test(property_triangulation_test SOURCES property_triangulation_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets)
sweepcircle_add_test(guarantee_test SOURCES guarantee_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets)
sweepcircle_add_test(kernel_archetype_test SOURCES kernel_archetype_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets)
sweepcircle_add_test(huge_pages_test SOURCES huge_pages_test.cpp
  LIBS sweepcircle::triangulation)
