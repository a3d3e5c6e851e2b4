bedshear_test(common tests_flatten.cpp tests_suggest.cpp tests_memory_budget.cpp tests_vec3.cpp
              tests_default_init.cpp)
