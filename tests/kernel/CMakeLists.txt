set(_kernel_test_sources predicates_test.cpp agreement_test.cpp stages_test.cpp)
if(CGAL_FOUND)
  sweepcircle_add_test(kernel_tests SOURCES ${_kernel_test_sources} cgal_adapter_test.cpp
                       LIBS sweepcircle::kernel CGAL)
else()
  sweepcircle_add_test(kernel_tests SOURCES ${_kernel_test_sources} LIBS sweepcircle::kernel)
endif()
