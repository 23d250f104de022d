# End-to-end tests of the ftcsynth executable: run it as a user would, check output and
# exit status.
ftc_add_test(cli_lti_test SOURCES lti_test.cc LIBS yaml-cpp)
target_compile_definitions(cli_lti_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>")
add_dependencies(cli_lti_test ftcsynth)
