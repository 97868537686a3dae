# SPDX-License-Identifier: MIT
# The sweepcircle command-line program and its readers/writers.

# sweepcircle_io: readers and writers of .node/.ele/text/bin points and OFF/OBJ/VTK/SVG meshes.
# Internal (not installed); the program, the tests and the fuzzers use it. Fuzz builds that need
# their own instrumentation can compile SWEEPCIRCLE_IO_SOURCES themselves.
set(SWEEPCIRCLE_IO_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/io/src/input.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/src/output.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/src/poly.cpp
  CACHE INTERNAL "sources of sweepcircle_io")
set(SWEEPCIRCLE_IO_INCLUDE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/io/include
  CACHE INTERNAL "include directory of sweepcircle_io")
add_library(sweepcircle_io STATIC ${SWEEPCIRCLE_IO_SOURCES})
target_include_directories(sweepcircle_io PUBLIC ${SWEEPCIRCLE_IO_INCLUDE_DIR})
target_link_libraries(sweepcircle_io PUBLIC sweepcircle::kernel PRIVATE sweepcircle_warnings)
target_compile_features(sweepcircle_io PUBLIC cxx_std_17)

# One source per kernel, so the (large) triangulation instantiations compile in parallel.
set(_cli_sources
  sweepcircle/main.cpp
  sweepcircle/commands.cpp
  sweepcircle/poly_command.cpp
  sweepcircle/triangle_command.cpp
  sweepcircle/quality.cpp
  sweepcircle/kernel_adaptive.cpp
  sweepcircle/kernel_exact.cpp
  sweepcircle/kernel_float.cpp)
if(CGAL_FOUND)
  list(APPEND _cli_sources sweepcircle/kernel_cgal.cpp)
endif()
add_executable(sweepcircle ${_cli_sources})
target_link_libraries(sweepcircle PRIVATE sweepcircle_io sweepcircle::triangulation
                      sweepcircle_point_sets sweepcircle_warnings)
target_compile_definitions(sweepcircle PRIVATE SWEEPCIRCLE_VERSION_STRING="${PROJECT_VERSION}")
if(CGAL_FOUND)
  target_link_libraries(sweepcircle PRIVATE CGAL::CGAL)
  target_compile_definitions(sweepcircle PRIVATE SWEEPCIRCLE_HAVE_CGAL=1)
endif()
install(TARGETS sweepcircle RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT sweepcircle_runtime)

