add_library(bedshear_dem Gravity.cpp RestitutionDamping.cpp ContactLawTable.cpp NeighbourList.cpp SpatialOrder.cpp ContactBatch.cpp ContactEnergy.cpp Contacts.cpp
            Walls.cpp DemSimulation.cpp ImpactSpeed.cpp)
add_library(bedshear::dem ALIAS bedshear_dem)
target_link_libraries(bedshear_dem PUBLIC bedshear::sim PRIVATE GSL::gsl bedshear_warnings)
# The contact loops: sqrt as a vector instruction (no errno), selects instead of branches (no
# trapping), and no floating-point contraction, so that a batch of contacts and a single contact
# give the same bits on every instruction set.
target_compile_options(bedshear_dem PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
