# SPDX-License-Identifier: MIT
# sweepcircle::kernel -- header-only exact predicates.
add_library(sweepcircle_kernel INTERFACE)
add_library(sweepcircle::kernel ALIAS sweepcircle_kernel)
set_target_properties(sweepcircle_kernel PROPERTIES EXPORT_NAME kernel)
target_include_directories(sweepcircle_kernel INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(sweepcircle_kernel INTERFACE cxx_std_17)
target_link_libraries(sweepcircle_kernel INTERFACE Boost::headers)
# The error bounds assume every product is rounded on its own: no contraction into FMA.
target_compile_options(sweepcircle_kernel INTERFACE
  $<$<OR:$<CXX_COMPILER_ID:GNU>,$<CXX_COMPILER_ID:Clang>>:-ffp-contract=off>)
if(SWEEPCIRCLE_HAVE_GMP)
  target_compile_definitions(sweepcircle_kernel INTERFACE SWEEPCIRCLE_HAVE_GMP=1)
  # sweepcircle::gmp: defined by cmake/SweepcircleDependencies.cmake in this build, and by
  # sweepcircleConfig.cmake for a user of the package (installed or build tree).
  target_link_libraries(sweepcircle_kernel INTERFACE sweepcircle::gmp)
endif()
