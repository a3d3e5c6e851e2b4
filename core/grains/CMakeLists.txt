add_library(bedshear_grains GrainSet.cpp Material.cpp Generation.cpp)
add_library(bedshear::grains ALIAS bedshear_grains)
target_link_libraries(bedshear_grains PUBLIC bedshear::common PRIVATE GSL::gsl bedshear_warnings)
