# Render benchmark (Google Benchmark) and the gallery of docs/render.md.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE bedshear::render benchmark::benchmark bedshear_warnings)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(render_gallery render_gallery.cpp)
target_link_libraries(render_gallery PRIVATE bedshear::render fmt::fmt bedshear_warnings)
target_include_directories(render_gallery PRIVATE ${PROJECT_SOURCE_DIR})
