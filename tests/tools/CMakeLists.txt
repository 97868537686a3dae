# SPDX-License-Identifier: MIT
# Tests of the sweepcircle program and its readers/writers.
if(NOT TARGET sweepcircle_io)
  return()  # SWEEPCIRCLE_BUILD_TOOLS=OFF
endif()
sweepcircle_add_test(tools_io_tests SOURCES io_test.cpp LIBS sweepcircle_io)

if(TARGET sweepcircle)
  # End to end: runs the built program on files in a temporary directory.
  sweepcircle_add_test(tools_cli_tests SOURCES cli_test.cpp LIBS sweepcircle_io sweepcircle_point_sets sweepcircle::triangulation)
  target_compile_definitions(tools_cli_tests PRIVATE
    SWEEPCIRCLE_CLI="$<TARGET_FILE:sweepcircle>"
    SWEEPCIRCLE_VERSION_STRING="${PROJECT_VERSION}")
  add_dependencies(tools_cli_tests sweepcircle)
endif()
