# End-to-end tests of the ftcsynth executable: run it as a user would, check output and
# exit status.
ftc_add_test(cli_lti_test SOURCES lti_test.cc LIBS yaml-cpp)
target_compile_definitions(cli_lti_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>")
add_dependencies(cli_lti_test ftcsynth)

# The committed headers of every design configuration are what ftcsynth produces now: every
# `NAME CONFIG` line of generated/manifest.txt (ftc_generated_headers) gets one test, so a new
# airframe's configuration is checked once its line is there, without editing this file.
ftc_generated_headers(ftc_cli_generated ${PROJECT_SOURCE_DIR})
foreach(config ${ftc_cli_generated_CONFIG_NAMES})
  set(config_file ${PROJECT_SOURCE_DIR}/${ftc_cli_generated_${config}_CONFIG})
  set(header ${PROJECT_SOURCE_DIR}/generated/${config}.hpp)
  # A robust design (top-level `uncertainty:`) tunes several rounds on a multiple of the models
  # (models/hexa_payload.yaml: about 4 times hexa's synthesis, docs/designs.md): its
  # regeneration is checked in the Release build only, as the determinism reruns below.
  file(STRINGS ${config_file} uncertainty_lines REGEX "^uncertainty:")
  if(uncertainty_lines AND FTC_SANITIZE)
    continue()
  endif()
  add_test(NAME generated_${config}_up_to_date
           COMMAND ${CMAKE_COMMAND} -DMODE=config -DEXE=$<TARGET_FILE:ftcsynth>
                   -DCONFIG=${config_file}
                   -DEXPECTED=${header}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated_check/${config}
                   -DTHREADS=2
                   -P ${PROJECT_SOURCE_DIR}/codegen/generated_headers.cmake)
  set_tests_properties(generated_${config}_up_to_date PROPERTIES TIMEOUT 600
                       FIXTURES_SETUP generated_${config}_run)
  # Determinism (docs/decisions.md): a second run with one thread gives the same header and
  # JSON report bytes as the up_to_date run (two threads), whose outputs it reuses. Checked in
  # the Release build; the sanitizer build (FTC_SANITIZE) runs every synthesis once under ASan
  # and UBSan in the up_to_date test, and a second, one-thread run there (2-4 min each) would
  # check nothing the Release run does not.
  if(FTC_SANITIZE)
    continue()
  endif()
  add_test(NAME generated_${config}_deterministic
           COMMAND ${CMAKE_COMMAND} -DMODE=deterministic -DEXE=$<TARGET_FILE:ftcsynth>
                   -DCONFIG=${config_file}
                   -DFIRST=${CMAKE_CURRENT_BINARY_DIR}/generated_check/${config}
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated_check/${config}_threads1
                   -DTHREADS=1
                   -P ${PROJECT_SOURCE_DIR}/codegen/generated_headers.cmake)
  set_tests_properties(generated_${config}_deterministic PROPERTIES TIMEOUT 600
                       FIXTURES_REQUIRED generated_${config}_run)
endforeach()

ftc_add_test(cli_evaluate_test SOURCES evaluate_test.cc LIBS yaml-cpp)
target_compile_definitions(cli_evaluate_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>")
add_dependencies(cli_evaluate_test ftcsynth)

# Synthesis failure modes (failure_inputs/) and the up-front output path checks, end to end.
ftc_add_test(cli_synthesize_failure_test SOURCES synthesize_failure_test.cc LIBS yaml-cpp)
target_compile_definitions(cli_synthesize_failure_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>")
add_dependencies(cli_synthesize_failure_test ftcsynth)
# The output path in-process: unstable gains refused, the optimiser seam (failing, lying).
ftc_add_test(cli_emit_outputs_test SOURCES emit_outputs_test.cc LIBS ftc::cli ftc::config)
ftc_add_test(cli_flight_verification_test SOURCES flight_verification_test.cc LIBS ftc::cli ftc::config)

# `ftcsynth sof`: progress and --quiet, and the JSON norm rechecked outside the tool.
ftc_add_test(cli_sof_test SOURCES sof_cli_test.cc LIBS ftc::benchmark ftc::lti ftc::io)
target_compile_definitions(cli_sof_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>")
add_dependencies(cli_sof_test ftcsynth)

# The exit status list (synth/io/exit_codes.h) pinned, and given alike by the three programs.
ftc_add_test(cli_exit_codes_test SOURCES exit_codes_test.cc LIBS ftc::io)
target_compile_definitions(cli_exit_codes_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>"
                           FTCCODEGEN_EXE="$<TARGET_FILE:ftccodegen>" FTCSIM_EXE="$<TARGET_FILE:ftcsim>")
add_dependencies(cli_exit_codes_test ftcsynth ftccodegen ftcsim)
