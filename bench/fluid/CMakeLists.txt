add_executable(bench_fluid bench_fluid.cpp)
target_link_libraries(bench_fluid PRIVATE bedshear::fluid benchmark::benchmark bedshear_warnings)
target_include_directories(bench_fluid PRIVATE ${PROJECT_SOURCE_DIR}/core)
