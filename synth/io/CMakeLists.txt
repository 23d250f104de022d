# User input and machine output: location-aware YAML/JSON reading, InputError, JSON writer.
ftc_add_library(io
  input_error.cc
  yaml_node.cc
  json.cc
  system_file.cc
  atomic_write.cc
  cpp_identifier.cc
  exit_codes.cc
)
target_link_libraries(ftc_io PUBLIC ftc::lti yaml-cpp Eigen3::Eigen)
