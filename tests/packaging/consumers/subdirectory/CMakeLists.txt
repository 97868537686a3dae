# A host project that vendors sweepcircle with add_subdirectory (tests/packaging/ci.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(sweepcircle_consumer_subdirectory LANGUAGES C CXX)

set(SWEEPCIRCLE_SOURCE_DIR "" CACHE PATH "the sweepcircle checkout")
add_subdirectory("${SWEEPCIRCLE_SOURCE_DIR}" sweepcircle)

include("${CMAKE_CURRENT_LIST_DIR}/../consumer_checks.cmake")
