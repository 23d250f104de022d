# codegen/: the header generator. ftc_codegen turns a GainSchedule and an Airframe (with its
# derived data) into the runtime's airframe header; it depends on airframe, control and io,
# never on the tuner or the goals. ftc_codegen_files and the ftccodegen tool add the file
# readers (synth/config) on top.
ftc_add_library(codegen
  sha256.cc
  cpp_literal.cc
  codegen_input.cc
  resolved_input.cc
  header_emitter.cc
  generate_header.cc
)
target_link_libraries(ftc_codegen PUBLIC ftc::airframe ftc::control ftc::io)

ftc_add_library(codegen_files generate_from_files.cc)
target_link_libraries(ftc_codegen_files PUBLIC ftc::codegen ftc::airframe_file ftc::config)

add_executable(ftccodegen ftccodegen_main.cc)
target_link_libraries(ftccodegen PRIVATE ftc::codegen_files ftc::version CLI11::CLI11 ftc_warnings)
set_target_properties(ftccodegen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Rewrites generated/*.hpp from generated/manifest.txt (review the diff, then commit).
add_custom_target(regenerate_generated_headers
  COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:ftccodegen> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DMODE=update -P ${PROJECT_SOURCE_DIR}/codegen/generated_headers.cmake
  DEPENDS ftccodegen
  COMMENT "Regenerating generated/*.hpp"
  VERBATIM)
