add_library(bedshear_sim Domain.cpp Simulation.cpp VelocityVerlet.cpp StateCheck.cpp)
add_library(bedshear::sim ALIAS bedshear_sim)
target_link_libraries(bedshear_sim PUBLIC bedshear::grains bedshear::mesh PRIVATE bedshear_warnings)
