add_library(bedshear_analysis Gci.cpp)
add_library(bedshear::analysis ALIAS bedshear_analysis)
target_link_libraries(bedshear_analysis PUBLIC bedshear::sim PRIVATE bedshear_warnings)
