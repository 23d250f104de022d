# Tuning goals (systune semantics): FRD gain profiles fitted to rational weights, goal
# definitions and their normalised values with gradients.
add_library(ftc_goals
  weight_fit.cc
)
add_library(ftc::goals ALIAS ftc_goals)
target_include_directories(ftc_goals PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_goals PUBLIC cxx_std_20)
target_link_libraries(ftc_goals PUBLIC ftc::lti Eigen3::Eigen PRIVATE ftc_warnings)
