# Controller structure: polynomial gain surfaces (gains scheduled on the fault level gamma).
ftc_add_library(control gain_surface.cc gain_schedule.cc)
target_link_libraries(ftc_control PUBLIC Eigen3::Eigen)
