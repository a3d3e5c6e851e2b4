bedshear_test(sim tests_velocity_verlet.cpp)
