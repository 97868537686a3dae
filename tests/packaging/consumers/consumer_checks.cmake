# SPDX-License-Identifier: MIT
# Shared by the add_subdirectory and FetchContent consumers: sweepcircle as a subproject adds no
# tests, tools or benchmarks, and its targets build the examples.
if(NOT SWEEPCIRCLE_SOURCE_DIR)
  message(FATAL_ERROR "pass -DSWEEPCIRCLE_SOURCE_DIR=<the sweepcircle checkout>")
endif()
foreach(option SWEEPCIRCLE_BUILD_TESTS SWEEPCIRCLE_BUILD_TOOLS SWEEPCIRCLE_BUILD_BENCH SWEEPCIRCLE_FUZZ)
  if(${option})
    message(FATAL_ERROR "${option} is ON although sweepcircle is not the top-level project")
  endif()
endforeach()
foreach(target sweepcircle::kernel sweepcircle::triangulation sweepcircle::c)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "sweepcircle as a subproject does not define ${target}")
  endif()
endforeach()

add_executable(consumer_cpp "${SWEEPCIRCLE_SOURCE_DIR}/examples/cpp/triangulate_mesh.cpp")
target_link_libraries(consumer_cpp PRIVATE sweepcircle::triangulation)
add_executable(consumer_c "${SWEEPCIRCLE_SOURCE_DIR}/examples/c/triangulate_mesh.c")
set_target_properties(consumer_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(consumer_c PRIVATE sweepcircle::c)
