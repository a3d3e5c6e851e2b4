bedshear_test(app tests_cli.cpp tests_cli_runs.cpp tests_cli_analyze.cpp tests_cli_estimate.cpp
  tests_cli_verify.cpp tests_cli_render.cpp)
target_compile_definitions(test_app PRIVATE BEDSHEAR_BINARY="$<TARGET_FILE:bedshear>")
add_dependencies(test_app bedshear)
