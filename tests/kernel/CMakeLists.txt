sweepcircle_add_test(kernel_tests SOURCES predicates_test.cpp LIBS sweepcircle::kernel)
