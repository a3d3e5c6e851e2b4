bedshear_test(probes tests_probes.cpp)
