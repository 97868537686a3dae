# Unit tests of the C API (sweepcircle::c). The packaging itself (install, find_package,
# add_subdirectory, FetchContent, pkg-config) is tested by ci.sh, which builds whole projects.
if(NOT TARGET sweepcircle_c)
  return()
endif()

sweepcircle_add_test(capi_test SOURCES capi_test.cpp LIBS sweepcircle::c sweepcircle::triangulation sweepcircle_point_sets)
target_compile_definitions(capi_test PRIVATE SWEEPCIRCLE_EXPECTED_VERSION="${PROJECT_VERSION}")

# The header as strict C99, used from a C program linked like a C user would.
enable_language(C)
add_executable(capi_c99_test capi_c99_test.c)
set_target_properties(capi_c99_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(capi_c99_test PRIVATE sweepcircle::c sweepcircle_warnings)
add_test(NAME capi_c99_test COMMAND capi_c99_test)
set_tests_properties(capi_c99_test PROPERTIES LABELS unit)
