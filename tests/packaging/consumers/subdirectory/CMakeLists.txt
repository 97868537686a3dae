# SPDX-License-Identifier: MIT
# A host project that vendors sweepcircle with add_subdirectory (tests/packaging/ci.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(sweepcircle_consumer_subdirectory LANGUAGES C CXX Fortran)

set(SWEEPCIRCLE_SOURCE_DIR "" CACHE PATH "the sweepcircle checkout")
add_subdirectory("${SWEEPCIRCLE_SOURCE_DIR}" sweepcircle)

include("${CMAKE_CURRENT_LIST_DIR}/../consumer_checks.cmake")

# The Fortran bindings, named by the same variable as in the installed package.
add_executable(consumer_fortran "${SWEEPCIRCLE_SOURCE_DIR}/examples/fortran/triangulate_mesh.f90"
                                "${sweepcircle_FORTRAN_MODULE_SOURCE}")
target_link_libraries(consumer_fortran PRIVATE sweepcircle::c)
