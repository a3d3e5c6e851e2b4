# Benchmarks (Google Benchmark), one folder per module.
add_subdirectory(render)
