bedshear_test(probes tests_probes.cpp tests_energy.cpp)
