# docs/parameters.md is generated from the schema; `make docs` regenerates it, and a test fails
# when the committed copy differs from what the schema says.
add_custom_target(docs
  COMMAND $<TARGET_FILE:bedshear> info --format markdown > ${CMAKE_CURRENT_SOURCE_DIR}/parameters.md
  DEPENDS bedshear
  COMMENT "Generating docs/parameters.md from the parameter schema")
add_test(NAME docs.parameters_up_to_date
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:bedshear> -DDOC=${CMAKE_CURRENT_SOURCE_DIR}/parameters.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_parameters.cmake)
# The README shows the suite's summary table (written by scripts/main.sh); this fails when its
# cases drift from the catalogue.
find_program(BEDSHEAR_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME docs.readme_summary_lists_the_suite
  COMMAND ${BEDSHEAR_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/readme_summary.py check
          $<TARGET_FILE:bedshear> ${PROJECT_SOURCE_DIR}/README.md)
