target_sources(bedshear_verification PRIVATE Impact.cpp HertzNormal.cpp Restitution.cpp
               HertzDtConvergence.cpp ObliqueImpact.cpp SettledBed.cpp)
target_link_libraries(bedshear_verification PUBLIC bedshear::dem)
bedshear_verification_case(hertz_normal)
bedshear_verification_case(restitution)
bedshear_verification_case(hertz_dt_convergence)
bedshear_verification_case(oblique_impact)
bedshear_verification_case(settled_bed)
