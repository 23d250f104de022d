# The bad-input corpus (README.md here): one ctest case per file, run through the real tools.
# The file list is compiled into the test (corpus_files.inc) from a glob that CMake re-runs
# at every build (CONFIGURE_DEPENDS), so that adding a file rebuilds the test and its cases
# are rediscovered.
file(GLOB_RECURSE ftc_bad_inputs CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
set(ftc_bad_inputs_list "")
foreach(f IN LISTS ftc_bad_inputs)
  string(APPEND ftc_bad_inputs_list "\"${f}\",\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/corpus_files.inc
     CONTENT "${ftc_bad_inputs_list}" @ONLY)

ftc_add_test(bad_inputs_test SOURCES bad_inputs_test.cc LIBS yaml-cpp)
target_include_directories(bad_inputs_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(bad_inputs_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>"
                                                   FTCSIM_EXE="$<TARGET_FILE:ftcsim>")
add_dependencies(bad_inputs_test ftcsynth ftcsim)
