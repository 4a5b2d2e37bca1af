cmake_minimum_required(VERSION 3.25)
project(yieldscale VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(YS_WITH_MPI "Build the MPI campaign runner when MPI is found" ON)
option(YS_BUILD_TESTS "Build the tests" ON)
option(YS_BUILD_BENCH "Build the benchmarks" ON)
set(YS_SKIP_ROOMS "" CACHE STRING "rooms to leave out of the build (development aid)")

add_library(ys_warnings INTERFACE)
target_compile_options(ys_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

# Release: -O3; no -ffast-math (bitwise reproducibility and IEEE semantics are part of the contract).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(GSL REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenMP)
find_package(tomlplusplus CONFIG REQUIRED)
if(YS_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()

execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE YS_GIT_DESCRIBE
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT YS_GIT_DESCRIBE)
  set(YS_GIT_DESCRIBE "unknown")
endif()

add_subdirectory(src)
if(YS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(YS_BUILD_BENCH)
  add_subdirectory(bench)
  add_subdirectory(validation)  # diagnostics of the validation studies (riverbed_profile)
endif()
