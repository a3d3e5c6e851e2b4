bedshear_test(analysis tests_gci.cpp tests_slab_volume.cpp tests_space_profiles.cpp
  tests_bed_levels.cpp tests_block_average.cpp tests_segregation.cpp tests_contact_angles.cpp
  tests_rheology.cpp tests_bed_analysis.cpp)
# End to end: a short run of the reduced sheared scene, analysed.
add_test(NAME analysis.end_to_end
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:bedshear>
          -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/loose_bed_sheared.toml
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/end_to_end -DEND=0.01
          -P ${CMAKE_CURRENT_SOURCE_DIR}/EndToEnd.cmake)
