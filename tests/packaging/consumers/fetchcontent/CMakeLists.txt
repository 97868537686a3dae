# SPDX-License-Identifier: MIT
# A host project that gets sweepcircle with FetchContent (tests/packaging/ci.sh builds it; the
# source is the local checkout, so no network).
cmake_minimum_required(VERSION 3.25)
project(sweepcircle_consumer_fetchcontent LANGUAGES C CXX)

set(SWEEPCIRCLE_SOURCE_DIR "" CACHE PATH "the sweepcircle checkout")
include(FetchContent)
FetchContent_Declare(sweepcircle SOURCE_DIR "${SWEEPCIRCLE_SOURCE_DIR}")
FetchContent_MakeAvailable(sweepcircle)

include("${CMAKE_CURRENT_LIST_DIR}/../consumer_checks.cmake")
