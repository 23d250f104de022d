add_library(ftc_lti
  state_space.cc
  interconnect.cc
  frequency_response.cc
  hinf_norm.cc
  poles.cc
  lyapunov.cc
  pole_placement.cc
  step_response.cc
  margins.cc
  minimal_realization.cc
)
add_library(ftc::lti ALIAS ftc_lti)
target_include_directories(ftc_lti PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_lti PUBLIC cxx_std_20)
target_link_libraries(ftc_lti PUBLIC Eigen3::Eigen PRIVATE ftc_warnings)
