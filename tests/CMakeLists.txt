# Unit and integration tests, one folder per core module.
include(GoogleTest)
function(bedshear_test name)
  add_executable(test_${name} ${ARGN})
  target_link_libraries(test_${name} PRIVATE GTest::gtest_main bedshear::verification bedshear_warnings)
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(analysis)
add_subdirectory(render)
