# SPDX-License-Identifier: MIT
# Thread safety (label threads: CI's ThreadSanitizer stage builds only this and runs
# ctest -L threads) and the limits/faults of the entry points.
if(NOT TARGET sweepcircle_c)
  return()
endif()
find_package(Threads REQUIRED)
add_executable(threads_test threads_test.cpp)
target_link_libraries(threads_test PRIVATE sweepcircle_warnings GTest::gtest_main
  sweepcircle::triangulation sweepcircle::c sweepcircle_point_sets Threads::Threads)
gtest_discover_tests(threads_test DISCOVERY_TIMEOUT 120 PROPERTIES LABELS threads)

# Its own executable: it replaces operator new (tests/support/fail_allocation.h).
sweepcircle_add_test(limits_test SOURCES limits_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/fail_allocation.cpp
  LIBS sweepcircle::triangulation sweepcircle::c sweepcircle_point_sets)
