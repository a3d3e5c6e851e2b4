bedshear_test(grains tests_generation.cpp)
