# Verification cases written as plain scene files, run through `bedshear run` and checked
# against their analytic references by check_scene: how users write their own checks.
add_executable(check_scene CheckScene.cpp)
target_link_libraries(check_scene PRIVATE bedshear::io bedshear_warnings)
foreach(name buoyancy settled_bed frozen_bed)
  add_test(NAME scene.${name}
    COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:bedshear> -DCHECK=$<TARGET_FILE:check_scene>
            -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/${name}.toml -DNAME=${name}
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunScene.cmake)
  set_tests_properties(scene.${name} PROPERTIES LABELS verification)
endforeach()
