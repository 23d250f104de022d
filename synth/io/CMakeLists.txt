# User input and machine output: location-aware YAML/JSON reading, InputError, JSON writer.
add_library(ftc_io
  input_error.cc
  yaml_node.cc
  json.cc
  system_file.cc
  atomic_write.cc
)
add_library(ftc::io ALIAS ftc_io)
target_include_directories(ftc_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_io PUBLIC cxx_std_20)
target_link_libraries(ftc_io PUBLIC ftc::lti yaml-cpp Eigen3::Eigen PRIVATE ftc_warnings)
