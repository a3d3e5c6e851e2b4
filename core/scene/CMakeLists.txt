add_library(bedshear_scene INTERFACE)
add_library(bedshear::scene ALIAS bedshear_scene)
target_link_libraries(bedshear_scene INTERFACE bedshear::effects)
