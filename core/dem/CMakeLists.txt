add_library(bedshear_dem Gravity.cpp RestitutionDamping.cpp NeighbourList.cpp Contacts.cpp
            Walls.cpp DemSimulation.cpp)
add_library(bedshear::dem ALIAS bedshear_dem)
target_link_libraries(bedshear_dem PUBLIC bedshear::sim PRIVATE GSL::gsl bedshear_warnings)
