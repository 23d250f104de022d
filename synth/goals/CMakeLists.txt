# Tuning goals (systune semantics): FRD gain profiles fitted to rational weights, goal
# plants closed by a static controller, the weighted-gain and pole-region goals with their
# gradients, requirements as plain data and their goals on a model.
add_library(ftc_goals
  weight_fit.cc
  goal_plant.cc
  weighted_gain_goal.cc
  pole_goal.cc
  requirement.cc
  goal.cc
)
add_library(ftc::goals ALIAS ftc_goals)
target_include_directories(ftc_goals PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_goals PUBLIC cxx_std_20)
target_link_libraries(ftc_goals PUBLIC ftc::lti Eigen3::Eigen PRIVATE ftc_warnings)
