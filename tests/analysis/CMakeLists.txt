bedshear_test(analysis tests_gci.cpp)
