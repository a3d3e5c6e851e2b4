bedshear_test(coupling tests_void_fraction.cpp tests_drag_laws.cpp tests_drag_law_properties.cpp tests_exchange.cpp
              tests_self_induced.cpp tests_drag_checkpoint.cpp tests_virtual_mass_checkpoint.cpp
              tests_hard_cases.cpp tests_coupled_solver.cpp tests_return_flow_liquid.cpp
              tests_return_flow_record.cpp tests_grain_samples.cpp tests_drag_answer.cpp)
target_link_libraries(test_coupling PRIVATE bedshear::coupling bedshear::fluid)
