add_library(bedshear_dem Gravity.cpp)
add_library(bedshear::dem ALIAS bedshear_dem)
target_link_libraries(bedshear_dem PUBLIC bedshear::sim PRIVATE bedshear_warnings)
