target_sources(bedshear_verification PRIVATE SettlingRun.cpp SettlingSphere.cpp
                                             SettlingSphereSteady.cpp Buoyancy.cpp FrozenBed.cpp
                                             MomentumBudget.cpp
                                             ExchangeMomentum.cpp
                                             SettledBedInLiquid.cpp)
target_link_libraries(bedshear_verification PRIVATE bedshear::coupling bedshear::fluid bedshear::dem bedshear::io
                      fmt::fmt)
bedshear_verification_case(settling_sphere)
bedshear_verification_case(settling_sphere_steady)
bedshear_verification_case(buoyancy)
bedshear_verification_case(frozen_bed)
bedshear_verification_case(exchange_momentum)
bedshear_verification_case(settled_bed_in_liquid)
