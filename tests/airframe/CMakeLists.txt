# Tests of synth/airframe and of its YAML reader synth/config/airframe_file.
ftc_add_test(airframe_test
  SOURCES control_allocation_test.cc lae_to_lve_test.cc pseudo_inverse_test.cc
          airframe_checks_test.cc mrac_model_test.cc
  LIBS ftc::airframe ftc::runtime)
target_include_directories(airframe_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
ftc_add_test(airframe_file_test SOURCES airframe_file_test.cc LIBS ftc::airframe_file)
