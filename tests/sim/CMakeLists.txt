bedshear_test(sim tests_velocity_verlet.cpp tests_phase_order.cpp)
