# SPDX-License-Identifier: MIT
# Fuzz targets (see fuzz/README.md).
#   SWEEPCIRCLE_FUZZ=ON (clang): real fuzzers, linked with the engine (libFuzzer by default).
#   otherwise (any compiler, ordinary test builds): each target linked with replay_main.cpp and
#   one ctest per target replaying fuzz/corpus/<target>/ and fuzz/crashers/<target>/.
set(SWEEPCIRCLE_FUZZ_ENGINE "-fsanitize=fuzzer" CACHE STRING
    "Link flags of the fuzzing engine (OSS-Fuzz passes its \$LIB_FUZZING_ENGINE here)")
set(SWEEPCIRCLE_FUZZ_SANITIZERS "address,undefined,float-divide-by-zero" CACHE STRING
    "Sanitizers of the fuzz build; empty when CXXFLAGS already carry them (OSS-Fuzz)")
set(SWEEPCIRCLE_FUZZ_COMPILE_FLAGS "-fsanitize=fuzzer-no-link" CACHE STRING
    "Coverage instrumentation of the fuzz build; empty when CXXFLAGS already carry it (OSS-Fuzz)")
option(SWEEPCIRCLE_FUZZ_CGAL "Triangulation fuzzer also compares with CGAL (when CGAL is found)" ON)

if(SWEEPCIRCLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SWEEPCIRCLE_FUZZ=ON needs clang (e.g. CXX=clang++-14, or afl-clang-fast++)")
  endif()
  set(_fuzz_compile_flags)
  set(_fuzz_link_flags)
  separate_arguments(_engine UNIX_COMMAND "${SWEEPCIRCLE_FUZZ_ENGINE}")
  if(SWEEPCIRCLE_FUZZ_SANITIZERS)
    list(APPEND _fuzz_compile_flags -fsanitize=${SWEEPCIRCLE_FUZZ_SANITIZERS}
         -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
    list(APPEND _fuzz_link_flags -fsanitize=${SWEEPCIRCLE_FUZZ_SANITIZERS})
  endif()
  separate_arguments(_instrument UNIX_COMMAND "${SWEEPCIRCLE_FUZZ_COMPILE_FLAGS}")
  list(APPEND _fuzz_compile_flags ${_instrument})
  list(APPEND _fuzz_link_flags ${_engine})
endif()

set(SWEEPCIRCLE_FUZZ_TARGETS "" CACHE INTERNAL "")
if(NOT SWEEPCIRCLE_FUZZ)
  add_library(sweepcircle_fuzz_replay OBJECT replay_main.cpp)
  target_link_libraries(sweepcircle_fuzz_replay PRIVATE sweepcircle_warnings)
  target_compile_features(sweepcircle_fuzz_replay PRIVATE cxx_std_17)
endif()

# sweepcircle_add_fuzzer(NAME SOURCES src... [LIBS lib...])
function(sweepcircle_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${F_SOURCES})
  target_link_libraries(${target} PRIVATE sweepcircle_warnings ${F_LIBS})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # crashers/<target>/ holds the reproducers of bugs found (fuzz/run.sh), so only some targets
  # have one; the corpus is always there (a missing one fails the replay).
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/crashers/${name})
  endif()
  if(SWEEPCIRCLE_FUZZ)
    target_compile_options(${target} PRIVATE ${_fuzz_compile_flags})
    target_link_options(${target} PRIVATE ${_fuzz_link_flags})
    # -runs=0: execute the given inputs once each, then stop.
    set(command ${target} -runs=0 ${inputs})
  else()
    target_link_libraries(${target} PRIVATE sweepcircle_fuzz_replay)
    set(command ${target} ${inputs})
  endif()
  if(SWEEPCIRCLE_BUILD_TESTS)
    add_test(NAME fuzz_replay_${name} COMMAND ${command})
    set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz)
  endif()
  set(SWEEPCIRCLE_FUZZ_TARGETS ${SWEEPCIRCLE_FUZZ_TARGETS} ${name} CACHE INTERNAL "")
endfunction()

foreach(predicate orient2d incircle orient3d insphere compare_distance)
  sweepcircle_add_fuzzer(${predicate} SOURCES ${predicate}.cpp LIBS sweepcircle::kernel)
endforeach()

sweepcircle_add_fuzzer(triangulation SOURCES triangulation.cpp LIBS sweepcircle::triangulation)
if(CGAL_FOUND AND SWEEPCIRCLE_FUZZ_CGAL)
  target_link_libraries(fuzz_triangulation PRIVATE CGAL::CGAL)
  target_compile_definitions(fuzz_triangulation PRIVATE SWEEPCIRCLE_FUZZ_HAVE_CGAL=1)
endif()

# Slow inputs as a bug class: the work of triangulate() within the guarantee's bound.
sweepcircle_add_fuzzer(work_bound SOURCES work_bound.cpp LIBS sweepcircle::triangulation)

# The constrained triangulation target (issue 10).
sweepcircle_add_fuzzer(constrained SOURCES constrained.cpp LIBS sweepcircle::triangulation)

# Quality meshing on the constrained triangulations (refine(), issue 11).
sweepcircle_add_fuzzer(refine SOURCES refine.cpp LIBS sweepcircle::triangulation)

# The verifier itself: corrupted triangulations judged by verify() and by the definition.
sweepcircle_add_fuzzer(verify SOURCES verify.cpp LIBS sweepcircle::triangulation)

# The command-line tool's readers, compiled into the target itself so that they carry the
# target's instrumentation and sanitizers. They are part of tools/, so no tools, no target.
if(SWEEPCIRCLE_BUILD_TOOLS)
  sweepcircle_add_fuzzer(parsers SOURCES parsers.cpp ${SWEEPCIRCLE_IO_SOURCES} LIBS sweepcircle::kernel)
  target_include_directories(fuzz_parsers PRIVATE ${SWEEPCIRCLE_IO_INCLUDE_DIR})
endif()

# All fuzzers at once: cmake --build B --target fuzzers
add_custom_target(fuzzers)
foreach(name ${SWEEPCIRCLE_FUZZ_TARGETS})
  add_dependencies(fuzzers fuzz_${name})
endforeach()

# The target names, for fuzz/run.sh and fuzz/ci.sh.
string(REPLACE ";" "\n" _fuzz_target_lines "${SWEEPCIRCLE_FUZZ_TARGETS}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/targets.txt "${_fuzz_target_lines}\n")
