# SPDX-License-Identifier: MIT
# Uses an installed sweepcircle: cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/it/is/installed
cmake_minimum_required(VERSION 3.16)
# C only: sweepcircle::c brings the C++ runtime it needs as a usage requirement.
project(sweepcircle_example_c LANGUAGES C)

find_package(sweepcircle 0.1 CONFIG REQUIRED COMPONENTS c)

add_executable(triangulate_mesh_c triangulate_mesh.c)
set_target_properties(triangulate_mesh_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(triangulate_mesh_c PRIVATE sweepcircle::c)
