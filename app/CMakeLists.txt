add_executable(bedshear main.cpp Verify.cpp Info.cpp)
target_link_libraries(bedshear PRIVATE bedshear::verification bedshear::effects CLI11::CLI11
                      fmt::fmt bedshear_warnings)
