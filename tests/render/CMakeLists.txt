# Render tests link only the render library (not the physics), so they build on their own.
add_executable(test_render tests_render.cpp tests_render_figures.cpp)
target_link_libraries(test_render PRIVATE GTest::gtest_main bedshear::render PNG::PNG
                      bedshear_warnings)
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR})
bedshear_discover(test_render)
