# SPDX-License-Identifier: MIT
# Uses an installed sweepcircle: cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/it/is/installed
cmake_minimum_required(VERSION 3.16)
project(sweepcircle_example_cpp LANGUAGES CXX)

find_package(sweepcircle 0.1 CONFIG REQUIRED)

add_executable(triangulate_mesh triangulate_mesh.cpp)
target_link_libraries(triangulate_mesh PRIVATE sweepcircle::triangulation)  # C++17 comes with it
