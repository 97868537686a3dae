# SPDX-License-Identifier: MIT
# Uses an installed sweepcircle: cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/it/is/installed
cmake_minimum_required(VERSION 3.16)
# Fortran only: sweepcircle::c brings the C++ runtime it needs as a usage requirement.
project(sweepcircle_example_fortran LANGUAGES Fortran)

find_package(sweepcircle 0.1 CONFIG REQUIRED COMPONENTS c)

# The module (iso_c_binding interface) ships as source with the package.
add_executable(triangulate_mesh_f triangulate_mesh.f90 ${sweepcircle_FORTRAN_MODULE_SOURCE})
target_link_libraries(triangulate_mesh_f PRIVATE sweepcircle::c)
