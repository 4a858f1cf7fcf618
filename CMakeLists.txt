cmake_minimum_required(VERSION 3.25)
project(keepaway3d VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(KA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KA_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(KA_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

# Determinism: no fused multiply-add contraction, no fast-math (errno is
# never read, so -fno-math-errno changes no value, only lets sqrt inline); the same
# binary gives the same numbers whatever the thread count.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off -fno-fast-math -fno-math-errno)
if(KA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
if(KA_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

enable_testing()
include(GoogleTest)
include(cmake/KaModule.cmake)

set(KA_TESTDATA_DIR "${CMAKE_SOURCE_DIR}/testdata")

add_subdirectory(src/core)
add_subdirectory(src/geometry)
add_subdirectory(src/sim)
add_subdirectory(src/track)
add_subdirectory(src/motion)
add_subdirectory(src/agent)
add_subdirectory(src/rl)
add_subdirectory(src/keepaway)
add_subdirectory(src/simspark)
add_subdirectory(src/live)
add_subdirectory(src/exp)
add_subdirectory(src/apps)
