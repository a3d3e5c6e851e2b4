add_library(bedshear_effects Registry.cpp RegistryLookup.cpp)
add_library(bedshear::effects ALIAS bedshear_effects)
target_link_libraries(bedshear_effects PUBLIC bedshear::sim bedshear::dem bedshear::fluid bedshear::coupling bedshear::probes PRIVATE bedshear_warnings)
