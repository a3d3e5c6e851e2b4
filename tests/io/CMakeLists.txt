bedshear_test(io tests_checkpoint.cpp tests_output.cpp tests_damaged_files.cpp tests_grain_forces.cpp
  tests_xdmf.cpp tests_trajectories.cpp tests_grain_order.cpp)
target_compile_definitions(test_io PRIVATE BEDSHEAR_DOCS="${PROJECT_SOURCE_DIR}/docs")
