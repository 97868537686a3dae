# SPDX-License-Identifier: MIT
# Every source file the project owns says its licence on its first line (the second after a
# `#!` line): `SPDX-License-Identifier: MIT`. Fails listing the files that do not.
#   cmake -DSOURCE_DIR=<checkout> -P check_spdx.cmake
# The files: those git tracks when SOURCE_DIR is a git checkout (it has .git), else every file
# under SOURCE_DIR except .git/ and build trees (directories holding a CMakeCache.txt).
# Owned sources: *.h *.hpp *.cpp *.c *.f90 *.py *.sh *.cmake *.gp *.yaml *.yml, *.cmake.in,
# *.pc.in, CMakeLists.txt, Dockerfile, .ci/run and everything in scripts/. Not the generated or
# collected data: fuzz/corpus/, fuzz/crashers/, bench/results/.
cmake_minimum_required(VERSION 3.25)
if(NOT SOURCE_DIR OR NOT IS_DIRECTORY "${SOURCE_DIR}")
  message(FATAL_ERROR "pass -DSOURCE_DIR=<the sweepcircle checkout>")
endif()
# A listing that found (almost) nothing would pass vacuously; the checker's own test passes 1.
if(NOT DEFINED MIN_FILES)
  set(MIN_FILES 100)
endif()

find_program(GIT_EXECUTABLE git)
if(EXISTS "${SOURCE_DIR}/.git" AND GIT_EXECUTABLE)
  set(how "git ls-files")
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" -c core.quotepath=off ls-files
    OUTPUT_VARIABLE listing RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "git ls-files failed in ${SOURCE_DIR} (${status})")
  endif()
  string(REPLACE ";" "\\;" listing "${listing}")
  string(REPLACE "\n" ";" files "${listing}")
else()
  set(how "a walk of the tree (not a git checkout)")
  file(GLOB_RECURSE files LIST_DIRECTORIES false RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/*")
  file(GLOB_RECURSE caches LIST_DIRECTORIES false RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/*CMakeCache.txt")
  set(skip "^\\.git/")
  foreach(cache IN LISTS caches)
    get_filename_component(dir "${cache}" DIRECTORY)
    if(dir STREQUAL "")
      message(FATAL_ERROR "${SOURCE_DIR} is itself a build tree")
    endif()
    string(REGEX REPLACE "([][.+*?^$()|\\\\])" "\\\\\\1" dir "${dir}")
    string(APPEND skip "|^${dir}/")
  endforeach()
  list(FILTER files EXCLUDE REGEX "${skip}")
endif()

set(owned_regex
  "(\\.(h|hpp|cpp|c|f90|py|sh|cmake|gp|yaml|yml)|\\.cmake\\.in|\\.pc\\.in|(^|/)CMakeLists\\.txt|(^|/)Dockerfile)$|^\\.ci/run$|^scripts/")
set(data_regex "^(fuzz/corpus|fuzz/crashers|bench/results)/")
set(checked 0)
set(missing "")
foreach(file IN LISTS files)
  if(NOT file MATCHES "${owned_regex}" OR file MATCHES "${data_regex}")
    continue()
  endif()
  if(NOT EXISTS "${SOURCE_DIR}/${file}")
    continue()  # tracked but deleted in this checkout
  endif()
  math(EXPR checked "${checked} + 1")
  # The identifier on line 1, or on line 2 below a #! line (CMake's regex: no ^ per line).
  file(READ "${SOURCE_DIR}/${file}" head LIMIT 1024)
  if(NOT head MATCHES "^(#![^\n]*\n)?[^\n]*SPDX-License-Identifier: MIT")
    string(APPEND missing "\n  ${file}")
  endif()
endforeach()

if(checked LESS MIN_FILES)
  message(FATAL_ERROR "only ${checked} source files found by ${how} in ${SOURCE_DIR} (expected ${MIN_FILES} or more)")
endif()
if(missing)
  message(FATAL_ERROR "no `SPDX-License-Identifier: MIT` on the first line (the second after #!) of:${missing}")
endif()
message(STATUS "spdx: ${checked} source files checked by ${how}: all say MIT")
