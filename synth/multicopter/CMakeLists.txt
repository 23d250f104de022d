# The paper's application: normalised loop models and the multi-model design problem.
ftc_add_library(multicopter
  loop_model.cc
  parameter_factors.cc
)
target_link_libraries(ftc_multicopter PUBLIC ftc::lti ftc::goals ftc::control PRIVATE fmt::fmt)
