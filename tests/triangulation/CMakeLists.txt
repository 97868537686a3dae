# Triangulation tests. One sweepcircle_add_test() per test file.
sweepcircle_add_test(verify_test SOURCES verify_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets CGAL)
sweepcircle_add_test(sweep_test SOURCES sweep_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets CGAL)
sweepcircle_add_test(differential_cgal_test SOURCES differential_cgal_test.cpp
  LIBS sweepcircle::triangulation sweepcircle_point_sets CGAL)
