# End-to-end tests of the ftcsynth executable: run it as a user would, check output and
# exit status.
ftc_add_test(cli_lti_test SOURCES lti_test.cc LIBS yaml-cpp)
target_compile_definitions(cli_lti_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>")
add_dependencies(cli_lti_test ftcsynth)

# The committed headers of every design configuration are what ftcsynth produces now.
foreach(config hexa hexa_nnppnp quad quad_x octo)
  add_test(NAME generated_${config}_up_to_date
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ftcsynth>
                   -DCONFIG=${PROJECT_SOURCE_DIR}/models/${config}.yaml
                   -DEXPECTED=${PROJECT_SOURCE_DIR}/generated/${config}.hpp
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated_check/${config}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.cmake)
  set_tests_properties(generated_${config}_up_to_date PROPERTIES TIMEOUT 600)
endforeach()

ftc_add_test(cli_evaluate_test SOURCES evaluate_test.cc LIBS yaml-cpp)
target_compile_definitions(cli_evaluate_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>")
add_dependencies(cli_evaluate_test ftcsynth)
