# CMake helpers of the project, included by the top-level CMakeLists.txt before any subdirectory.

# ftc_generated_headers(PREFIX SOURCE_DIR): the list of generated/*.hpp (generated/manifest.txt).
include(${CMAKE_CURRENT_LIST_DIR}/ftc_generated.cmake)

# ftc_add_library(NAME SOURCES...) makes the library ftc_NAME and its alias ftc::NAME, with the
# repository root as its public include directory (includes are "synth/lti/state_space.h"),
# C++20, and the project's warnings (ftc_warnings, private: not passed on to dependants). The
# caller adds the library's own dependencies with target_link_libraries(ftc_NAME PUBLIC|PRIVATE
# ...). The runtime (runtime/CMakeLists.txt) is not made with it: it is header-only C++17 and
# also builds as a project of its own.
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
