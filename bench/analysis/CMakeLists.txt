# The analyze benchmark's synthetic run (analyze_10k.sh times bedshear analyze on it).
add_executable(make_analysis_run make_run.cpp)
target_link_libraries(make_analysis_run PRIVATE bedshear::io fmt::fmt bedshear_warnings)
target_include_directories(make_analysis_run PRIVATE ${PROJECT_SOURCE_DIR})
