# The campaign workflow (workflow/Snakefile) end to end on the tiny campaign: with Snakemake's
# local executor, and through the SLURM profile on a private single-node cluster where SLURM is
# installed and the tests run as root (skipped otherwise). Debian's Python: it has h5py.
# The reduction study's page writer and the figure shrinker on files the test builds (seconds).
add_test(NAME workflow.reduction_scripts
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_reduction_scripts.py
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/reduction_scripts)
# The column model of the settled bed's rattling mode (docs/coupling.md), against the methods'
# stability functions and the damped oscillator (seconds).
add_test(NAME workflow.settled_bed_mode
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_settled_bed_mode.py ${PROJECT_SOURCE_DIR})
find_program(BEDSHEAR_SNAKEMAKE snakemake)
if(NOT BEDSHEAR_SNAKEMAKE)
  message(STATUS "snakemake not found: the campaign tests are not registered")
  return()
endif()
set(campaign ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign.py)
add_test(NAME workflow.tiny_campaign
  COMMAND /usr/bin/python3 ${campaign} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:bedshear>
          ${CMAKE_CURRENT_BINARY_DIR}/tiny_campaign)
add_test(NAME workflow.tiny_campaign_slurm
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/campaign_slurm.sh ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:bedshear> ${CMAKE_CURRENT_BINARY_DIR}/tiny_campaign_slurm)
# Both use two cores: one at a time.
set_tests_properties(workflow.tiny_campaign workflow.tiny_campaign_slurm PROPERTIES
  TIMEOUT 900 RESOURCE_LOCK two_cores SKIP_RETURN_CODE 77)
# The accuracy-cost atlas's quick variant through scripts/atlas.sh (docs/atlas.md), and the
# atlas page's GCI on Celik's worked example.
add_test(NAME workflow.atlas_quick
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_atlas.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:bedshear> ${CMAKE_CURRENT_BINARY_DIR}/atlas_quick)
set_tests_properties(workflow.atlas_quick PROPERTIES TIMEOUT 900 RESOURCE_LOCK two_cores)
add_test(NAME workflow.atlas_gci
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_gci.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:bedshear>)
