bedshear_test(interop tests_liggghts_dump.cpp tests_liggghts_import.cpp tests_liggghts_export.cpp)
target_link_libraries(test_interop PRIVATE bedshear::interop)
target_compile_definitions(test_interop PRIVATE BEDSHEAR_INTEROP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  BEDSHEAR_BINARY="$<TARGET_FILE:bedshear>")
add_dependencies(test_interop bedshear)

# With Debian's liggghts (scripts/install-deps.sh): export, LIGGGHTS run, import, analyze and
# render; and the dry reduced settle run in both codes, settled beds compared. Each is skipped,
# saying so, where liggghts is not installed (exit 77). Debian's Python first: it has h5py.
find_program(BEDSHEAR_INTEROP_PYTHON NAMES python3 HINTS /usr/bin NO_DEFAULT_PATH)
find_program(BEDSHEAR_INTEROP_PYTHON NAMES python3)
add_test(NAME interop.liggghts_end_to_end
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_end_to_end.sh $<TARGET_FILE:bedshear>
          ${CMAKE_CURRENT_SOURCE_DIR}/data ${BEDSHEAR_INTEROP_PYTHON}
          ${CMAKE_CURRENT_BINARY_DIR}/out/end_to_end)
add_test(NAME interop.liggghts_settle_comparison
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/liggghts_settle_comparison.sh $<TARGET_FILE:bedshear>
          ${PROJECT_SOURCE_DIR}/cases/reduced/settle.toml ${BEDSHEAR_INTEROP_PYTHON}
          ${CMAKE_CURRENT_SOURCE_DIR}/compare_settled.py ${CMAKE_CURRENT_BINARY_DIR}/out/settle)
set_tests_properties(interop.liggghts_end_to_end interop.liggghts_settle_comparison
  PROPERTIES SKIP_RETURN_CODE 77)
set_tests_properties(interop.liggghts_settle_comparison PROPERTIES TIMEOUT 1200)
