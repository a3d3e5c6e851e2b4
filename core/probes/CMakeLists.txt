add_library(bedshear_probes WallForce.cpp FlowRate.cpp FluidVelocity.cpp Momentum.cpp Energy.cpp)
add_library(bedshear::probes ALIAS bedshear_probes)
target_link_libraries(bedshear_probes PUBLIC bedshear::sim bedshear::coupling PRIVATE bedshear_warnings)
