# docs/parameters.md is generated from the schema; `make docs` regenerates it, and a test fails
# when the committed copy differs from what the schema says.
add_custom_target(docs
  COMMAND $<TARGET_FILE:bedshear> info --format markdown > ${CMAKE_CURRENT_SOURCE_DIR}/parameters.md
  DEPENDS bedshear
  COMMENT "Generating docs/parameters.md from the parameter schema")
add_test(NAME docs.parameters_up_to_date
  COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE:bedshear> -DDOC=${CMAKE_CURRENT_SOURCE_DIR}/parameters.md
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_parameters.cmake)
