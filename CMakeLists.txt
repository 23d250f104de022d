cmake_minimum_required(VERSION 3.25)
project(ftcsynth VERSION 0.1.0 LANGUAGES C CXX)

# ftcsynth: structured multi-model H-infinity synthesis of fault-tolerant multicopter
# controllers (synth/), a deterministic header generator (codegen/), an embeddable runtime
# (runtime/) and a nonlinear simulator (sim/). See README.md.

option(FTC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FTC_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FTC_BENCH_SLICOT "Link SLICOT into the benchmarks for side-by-side figures" ON)
option(FTC_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(FTC_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; implies ASan + UBSan)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# FTC_SANITIZE: every target (libraries, tools, tests) with ASan + UBSan; any finding aborts
# the program (-fno-sanitize-recover=all), so a ctest run is clean only if no report occurred.
# Used by build-asan in the README's test command.
if(FTC_SANITIZE OR FTC_FUZZ)
  set(FTC_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
                          -fno-omit-frame-pointer)
  add_compile_options(${FTC_SANITIZER_FLAGS} -O1 -g)
  add_link_options(${FTC_SANITIZER_FLAGS})
endif()
# FTC_FUZZ: the libFuzzer targets of tests/fuzz (README.md there); needs clang. Every target
# gets libFuzzer's coverage instrumentation; the fuzz_* programs link libFuzzer itself.
if(FTC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FTC_FUZZ=ON needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Warnings for our own targets (not for dependencies).
add_library(ftc_warnings INTERFACE)
target_compile_options(ftc_warnings INTERFACE -Wall -Wextra -Wpedantic)

add_subdirectory(runtime)
add_subdirectory(plot)
add_subdirectory(synth)
add_subdirectory(codegen)
add_subdirectory(sim)

if(FTC_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(FTC_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
