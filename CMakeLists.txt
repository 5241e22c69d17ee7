# wetdem: a validation-first DEM of wet granular materials and the verification harness for
# Wang & Li (2015), Powder Technology. See README.md for the two commands that set everything up.
cmake_minimum_required(VERSION 3.25)
project(wetdem VERSION 0.1.0 DESCRIPTION "Wet granular DEM with capillary bridges, verified" LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release by default)" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(WETDEM_BUILD_TESTS "Build the Catch2 test suite" ON)
option(WETDEM_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(WETDEM_WERROR "Treat warnings as errors" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(wetdemDependencies)
include(wetdemWarnings)

add_subdirectory(model)
add_subdirectory(verification)
add_subdirectory(cli)

if(WETDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(WETDEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(python) # optional: skipped with a message without pybind11-dev / python3-dev

include(wetdemInstall)
