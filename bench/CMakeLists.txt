# Benchmarks (Google Benchmark), one folder per module.
add_subdirectory(dem)
add_subdirectory(render)
add_subdirectory(fluid)
add_subdirectory(analysis)
