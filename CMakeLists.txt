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

# The project's CMake helpers, defined before any subdirectory.

# ftc_generated_headers(PREFIX SOURCE_DIR): the list of generated/*.hpp (generated/manifest.txt).
include(codegen/ftc_generated.cmake)

# ftc_add_library(NAME SOURCES...) makes the library ftc_NAME and its alias ftc::NAME, with the
# repository root as its public include directory (includes are "synth/lti/state_space.h"),
# C++20, and the project's warnings (ftc_warnings, private: not passed on to dependants). The
# caller adds the library's own dependencies with target_link_libraries(ftc_NAME PUBLIC|PRIVATE
# ...). Two libraries are not made with it: the runtime (runtime/CMakeLists.txt), header-only
# C++17 that also builds as a project of its own, and ftc::parallel (synth/parallel), a
# header-only INTERFACE library with no sources to compile.
function(ftc_add_library name)
  add_library(ftc_${name} ${ARGN})
  add_library(ftc::${name} ALIAS ftc_${name})
  target_include_directories(ftc_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_features(ftc_${name} PUBLIC cxx_std_20)
  target_link_libraries(ftc_${name} PRIVATE ftc_warnings)
endfunction()

# ftc_add_test(NAME [ONE_CTEST] SOURCES... LIBS ...) builds one GoogleTest program and
# registers its tests with ctest, one ctest per test case; with ONE_CTEST the whole program is
# one ctest (for programs with hundreds of table-driven cases sharing one expensive set-up,
# e.g. parsing a reference file: one process instead of one per case). Test data paths are
# passed as FTC_SOURCE_DIR. Needs include(GoogleTest) (done by the top-level CMakeLists.txt).
function(ftc_add_test name)
  cmake_parse_arguments(T "ONE_CTEST" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main ftc_warnings)
  target_compile_definitions(${name} PRIVATE FTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  if(T_ONE_CTEST)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endif()
endfunction()

# The version and the build's identity: FTC_VERSION (from project()) and FTC_BUILD_ID (compiler,
# build type, sanitizers) in "ftc_version.h" (link ftc::version).
configure_file(synth/base/ftc_version.h.in ${PROJECT_BINARY_DIR}/include/ftc_version.h @ONLY)
add_library(ftc_version INTERFACE)
add_library(ftc::version ALIAS ftc_version)
target_include_directories(ftc_version INTERFACE ${PROJECT_BINARY_DIR}/include)

add_subdirectory(runtime)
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
