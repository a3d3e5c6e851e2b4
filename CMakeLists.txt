cmake_minimum_required(VERSION 3.25)
project(bedshear VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BEDSHEAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BEDSHEAR_WERROR "Treat warnings as errors" ON)

add_library(bedshear_warnings INTERFACE)
target_compile_options(bedshear_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion
                       # GCC 12 false positives inside libstdc++'s string and variant at -O2/-O3
                       # (GCC bugs 105329, 105651, 106199): real errors here are caught by ASan.
                       -Wno-restrict -Wno-free-nonheap-object -Wno-maybe-uninitialized)
if(BEDSHEAR_WERROR)
  target_compile_options(bedshear_warnings INTERFACE -Werror)
endif()
if(BEDSHEAR_SANITIZE)
  # float-cast-overflow is not part of GCC's "undefined": a huge double converted to an int is
  # how hostile numbers in a scene would reach an index.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined,float-cast-overflow)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  add_compile_definitions(BEDSHEAR_SANITIZED)  # for the tests that time the optimised build
endif()

include(cmake/Dependencies.cmake)
enable_testing()

add_subdirectory(core)
add_subdirectory(render)
add_subdirectory(verification)
add_subdirectory(cases)
add_subdirectory(app)
add_subdirectory(tests)
if(benchmark_FOUND)
  add_subdirectory(bench)
endif()
add_subdirectory(docs)
