# Fuzzing of the input loaders (README.md in this folder). The harnesses are one library,
# shared by the libFuzzer programs (FTC_FUZZ=ON, clang only) and by fuzz_corpus_test, which
# every build runs: it replays the committed corpus and crash reproducers through the same
# harness functions, without libFuzzer.
add_library(ftc_fuzz_harness STATIC config_harness.cc scenario_harness.cc)
target_include_directories(ftc_fuzz_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(ftc_fuzz_harness PUBLIC FTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ftc_fuzz_harness PUBLIC ftc::config ftc::sim PRIVATE ftc_warnings)

ftc_add_test(fuzz_corpus_test SOURCES corpus_test.cc LIBS ftc_fuzz_harness)

if(FTC_FUZZ)
  foreach(target config scenario)
    add_executable(fuzz_${target} ${target}_fuzzer.cc)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE ftc_fuzz_harness ftc_warnings)
    set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  endforeach()
endif()
