# User input and machine output: location-aware YAML/JSON reading, InputError, JSON writer.
# InputError alone: standard library only, so that the plot writer (plot/) can report a bad
# output folder without depending on the rest of io (lti, Eigen, yaml-cpp).
add_library(ftc_input_error input_error.cc)
add_library(ftc::input_error ALIAS ftc_input_error)
target_include_directories(ftc_input_error PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_input_error PUBLIC cxx_std_20)
target_link_libraries(ftc_input_error PRIVATE ftc_warnings)

add_library(ftc_io
  yaml_node.cc
  json.cc
  system_file.cc
  atomic_write.cc
)
add_library(ftc::io ALIAS ftc_io)
target_include_directories(ftc_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_io PUBLIC cxx_std_20)
target_link_libraries(ftc_io PUBLIC ftc::input_error ftc::lti yaml-cpp Eigen3::Eigen PRIVATE ftc_warnings)
