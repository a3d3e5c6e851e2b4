add_library(bedshear_scene SceneSchema.cpp InitialOverlaps.cpp Fingerprint.cpp TomlDepth.cpp TomlValidate.cpp SceneReader.cpp Build.cpp CostModel.cpp)
add_library(bedshear::scene ALIAS bedshear_scene)
target_link_libraries(bedshear_scene PUBLIC bedshear::effects bedshear::io PRIVATE toml11::toml11 bedshear_warnings)
