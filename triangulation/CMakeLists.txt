# SPDX-License-Identifier: MIT
# sweepcircle::triangulation -- the sweep-circle Delaunay triangulation, templated over the kernel.
add_library(sweepcircle_triangulation INTERFACE)
add_library(sweepcircle::triangulation ALIAS sweepcircle_triangulation)
set_target_properties(sweepcircle_triangulation PROPERTIES EXPORT_NAME triangulation)
target_include_directories(sweepcircle_triangulation INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sweepcircle_triangulation INTERFACE sweepcircle::kernel)
