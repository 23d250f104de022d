# Tests mirror the source tree: tests/lti for synth/lti, tests/io for synth/io, ...
# ftc_add_test(NAME SOURCES... LIBS ...) builds one GoogleTest program and registers its
# tests with ctest. Test data paths are passed as FTC_SOURCE_DIR.
function(ftc_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main ftc_warnings)
  target_compile_definitions(${name} PRIVATE FTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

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
