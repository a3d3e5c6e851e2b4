# Verification cases: each compares with an independent reference and reports its cost.
add_library(bedshear_verification Report.cpp ReportDocument.cpp Catalogue.cpp)
add_library(bedshear::verification ALIAS bedshear_verification)
target_include_directories(bedshear_verification PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(bedshear_verification PUBLIC bedshear::scene bedshear::analysis
                      PRIVATE bedshear_warnings)

# Registers a case as a ctest running the quick variant through the command line.
function(bedshear_verification_case name)
  add_test(NAME verify.${name} COMMAND bedshear verify --quick --case ${name})
  set_tests_properties(verify.${name} PROPERTIES LABELS verification)
  if(BEDSHEAR_SANITIZE)
    set_tests_properties(verify.${name} PROPERTIES ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizer/lsan.supp")
  endif()
endfunction()

add_subdirectory(analysis)  # GCI
add_subdirectory(dem)       # Hertz impacts, restitution, step convergence, oblique impacts, settled bed
add_subdirectory(fluid)     # Couette, duct series, GCI
add_subdirectory(coupling)  # settling sphere, buoyancy, frozen bed, momentum budget
add_subdirectory(hard)      # the stability suite: hard cases and the largest step that holds
add_subdirectory(scenes)    # the same checks as plain scene files through the command line
