add_executable(bedshear main.cpp Run.cpp Verify.cpp Info.cpp Render.cpp)
target_include_directories(bedshear PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bedshear PRIVATE bedshear::verification bedshear::scene bedshear::io bedshear::render
                      CLI11::CLI11 fmt::fmt bedshear_warnings)
