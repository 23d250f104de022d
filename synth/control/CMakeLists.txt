# Controller structure: polynomial gain surfaces (gains scheduled on the fault level gamma).
add_library(ftc_control gain_surface.cc gain_schedule.cc)
add_library(ftc::control ALIAS ftc_control)
target_include_directories(ftc_control PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_control PUBLIC cxx_std_20)
target_link_libraries(ftc_control PUBLIC Eigen3::Eigen PRIVATE ftc_warnings)
