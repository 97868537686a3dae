# SPDX-License-Identifier: MIT
set(_kernel_test_sources predicates_test.cpp agreement_test.cpp stages_test.cpp fixed_width_test.cpp)
if(CGAL_FOUND)
  sweepcircle_add_test(kernel_tests SOURCES ${_kernel_test_sources} cgal_adapter_test.cpp
                       LIBS sweepcircle::kernel CGAL)
else()
  sweepcircle_add_test(kernel_tests SOURCES ${_kernel_test_sources} LIBS sweepcircle::kernel)
endif()
# g++ 12 at -O2 with ASan reports a false -Wmaybe-uninitialized inside Boost's cpp_int (through
# boost::rational::normalize for cpp_rational); it is in Boost, not in this project.
if(TARGET kernel_tests AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(kernel_tests PRIVATE -Wno-maybe-uninitialized)
endif()

# Allocation failure around the predicates and the C API (replaces the global operator new).
if(TARGET sweepcircle_c)
  sweepcircle_add_test(kernel_oom_test SOURCES kernel_oom_test.cpp LIBS sweepcircle::kernel sweepcircle::c)
  target_compile_definitions(kernel_oom_test PRIVATE SWEEPCIRCLE_TEST_CAPI=1)
else()
  sweepcircle_add_test(kernel_oom_test SOURCES kernel_oom_test.cpp LIBS sweepcircle::kernel)
endif()

# The debug-mode finiteness assertion, compiled with NDEBUG undefined in every build type.
sweepcircle_add_test(kernel_finite_assert_test SOURCES finite_assert_test.cpp LIBS sweepcircle::kernel)
target_compile_options(kernel_finite_assert_test PRIVATE -UNDEBUG)

# Compiled as C++14, every public header stops with one clear message (fp_environment.h).
foreach(compiler g++ clang++)
  find_program(_c14_${compiler} ${compiler})
  if(_c14_${compiler})
    add_test(NAME public_headers_refuse_cxx14_${compiler}
      COMMAND ${_c14_${compiler}} -std=c++14 -fsyntax-only -Wfatal-errors
              -I${PROJECT_SOURCE_DIR}/kernel/include -I${PROJECT_SOURCE_DIR}/triangulation/include
              -x c++ ${PROJECT_SOURCE_DIR}/tests/support/all_public_headers.cpp)
    # -Wfatal-errors: the message must be the first error, not "exponent has no digits".
    set_tests_properties(public_headers_refuse_cxx14_${compiler} PROPERTIES LABELS unit
      PASS_REGULAR_EXPRESSION "error: [^\n]*sweepcircle needs C\\+\\+17")
  endif()
endforeach()
