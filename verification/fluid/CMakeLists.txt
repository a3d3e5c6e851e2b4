target_sources(bedshear_verification PRIVATE FlowSeries.cpp Duct.cpp CouettePlane.cpp
               CouetteStartup.cpp DuctBoxCase.cpp DuctGci.cpp)
target_link_libraries(bedshear_verification PUBLIC bedshear::fluid)
bedshear_verification_case(couette_plane)
bedshear_verification_case(couette_startup)
bedshear_verification_case(duct_box)
bedshear_verification_case(duct_gci)
