bedshear_test(fluid tests_operators.cpp tests_solver.cpp tests_hard_cases.cpp tests_effect.cpp
              tests_convection.cpp tests_integrator.cpp tests_projection.cpp)
