# Tuning goals (systune semantics): FRD gain profiles fitted to rational weights, goal
# plants closed by a static controller, the weighted-gain and pole-region goals with their
# gradients, requirements as plain data and their goals on a model.
ftc_add_library(goals
  weight_fit.cc
  goal_plant.cc
  weighted_gain_goal.cc
  pole_goal.cc
  evaluation_memo.cc
  requirement.cc
  goal.cc
)
target_link_libraries(ftc_goals PUBLIC ftc::lti Eigen3::Eigen PRIVATE fmt::fmt)
