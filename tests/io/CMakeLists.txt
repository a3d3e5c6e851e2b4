bedshear_test(io tests_checkpoint.cpp tests_output.cpp tests_damaged_files.cpp)
