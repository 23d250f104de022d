# The commands of ftcsynth as a library (so they can be tested), and the executable, which
# only parses arguments and calls them.
ftc_add_library(cli lti_command.cc evaluate_command.cc synthesize_command.cc sof_command.cc
            flight_verification.cc)
target_link_libraries(ftc_cli PUBLIC ftc::io ftc::lti ftc::config ftc::design ftc::report ftc::benchmark
                      ftc::codegen ftc::plots ftc::sim fmt::fmt PRIVATE ftc::version)

add_executable(ftcsynth main.cc)
target_link_libraries(ftcsynth PRIVATE ftc::cli ftc::version CLI11::CLI11 fmt::fmt ftc_warnings)
set_target_properties(ftcsynth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
