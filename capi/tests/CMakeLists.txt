# SPDX-License-Identifier: MIT
# Unit tests of the C API (sweepcircle::c), beside it; added by tests/CMakeLists.txt, where
# GoogleTest is found. The packaging itself (install, find_package, add_subdirectory,
# FetchContent, pkg-config) is tested by tests/packaging/ci.sh, which builds whole projects.

sweepcircle_add_test(capi_test SOURCES capi_test.cpp LIBS sweepcircle::c sweepcircle::triangulation sweepcircle_point_sets)
target_compile_definitions(capi_test PRIVATE SWEEPCIRCLE_EXPECTED_VERSION="${PROJECT_VERSION}")

# The header as strict C99, used from a C program linked like a C user would.
enable_language(C)
add_executable(capi_c99_test capi_c99_test.c)
set_target_properties(capi_c99_test PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_link_libraries(capi_c99_test PRIVATE sweepcircle::c sweepcircle_warnings)
add_test(NAME capi_c99_test COMMAND capi_c99_test)
set_tests_properties(capi_c99_test PROPERTIES LABELS unit)

# The header on its own, warning-free as strict C99 and as C++11 with every compiler found, and
# the Fortran module as strict Fortran 2018.
set(_capi_header "${PROJECT_SOURCE_DIR}/capi/include/sweepcircle/sweepcircle.h")
set(_capi_strict -Wall -Wextra -Wpedantic -Werror -fsyntax-only -I${PROJECT_SOURCE_DIR}/capi/include)
foreach(compiler gcc clang g++ clang++)
  find_program(_capi_${compiler} ${compiler})
  if(_capi_${compiler})
    if(compiler MATCHES "\\+\\+$")
      set(_capi_lang -std=c++11 -x c++)
    else()
      set(_capi_lang -std=c99 -x c)
    endif()
    add_test(NAME capi_header_compiles_cleanly_${compiler}
      COMMAND ${_capi_${compiler}} ${_capi_lang} ${_capi_strict} ${_capi_header})
  endif()
endforeach()
find_program(_capi_gfortran gfortran)
if(_capi_gfortran)
  add_test(NAME capi_fortran_module_compiles_cleanly
    COMMAND ${_capi_gfortran} -std=f2018 -Wall -Wextra -pedantic -Werror -fsyntax-only
            -J ${CMAKE_CURRENT_BINARY_DIR} ${sweepcircle_FORTRAN_MODULE_SOURCE})
endif()

# Out of memory at every allocation of a call (its own executable: it replaces operator new).
sweepcircle_add_test(capi_oom_test SOURCES capi_oom_test.cpp LIBS sweepcircle::c sweepcircle_point_sets)

# The Fortran layer of the module (native arrays, 1-based numbers), when a Fortran compiler exists.
include(CheckLanguage)
check_language(Fortran)
if(CMAKE_Fortran_COMPILER)
  enable_language(Fortran)
  add_executable(fortran_api_test fortran_api_test.f90 ${sweepcircle_FORTRAN_MODULE_SOURCE})
  target_link_libraries(fortran_api_test PRIVATE sweepcircle::c)
  add_test(NAME fortran_api_test COMMAND fortran_api_test)
  set_tests_properties(fortran_api_test PROPERTIES LABELS unit)
endif()
