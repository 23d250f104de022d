# User input and machine output: location-aware YAML/JSON reading, InputError, JSON writer.
# InputError alone: standard library only, so that the plot writer (synth/plot) can report a bad
# output folder without depending on the rest of io (lti, Eigen, yaml-cpp).
ftc_add_library(input_error input_error.cc)

ftc_add_library(io
  yaml_node.cc
  json.cc
  system_file.cc
  atomic_write.cc
  cpp_identifier.cc
  exit_codes.cc
)
target_link_libraries(ftc_io PUBLIC ftc::input_error ftc::lti yaml-cpp Eigen3::Eigen)
