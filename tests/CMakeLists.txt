# Tests mirror the source tree: tests/lti for synth/lti, tests/io for synth/io, ...
# ftc_add_test(NAME [ONE_CTEST] SOURCES... LIBS ...) builds one GoogleTest program and
# registers its tests with ctest, one ctest per test case; with ONE_CTEST the whole program is
# one ctest (for programs with hundreds of table-driven cases sharing one expensive set-up,
# e.g. parsing a reference file: one process instead of one per case). Test data paths are
# passed as FTC_SOURCE_DIR.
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

add_subdirectory(parallel)
add_subdirectory(lti)
add_subdirectory(io)
add_subdirectory(goals)
add_subdirectory(control)
add_subdirectory(multicopter)
add_subdirectory(config)
add_subdirectory(design)
add_subdirectory(cli)
add_subdirectory(runtime)
add_subdirectory(airframe)
add_subdirectory(codegen)
add_subdirectory(tuner)
add_subdirectory(report)
add_subdirectory(benchmark)
add_subdirectory(sim)
add_subdirectory(bad_inputs)
add_subdirectory(fuzz)
