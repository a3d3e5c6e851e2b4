add_library(bedshear_mesh Grid.cpp)
add_library(bedshear::mesh ALIAS bedshear_mesh)
target_link_libraries(bedshear_mesh PUBLIC bedshear::common PRIVATE bedshear_warnings)
