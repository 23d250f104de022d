ftc_add_test(goals_weight_fit_test SOURCES weight_fit_test.cc LIBS ftc::goals)
ftc_add_test(goals_evaluation_memo_test SOURCES evaluation_memo_test.cc LIBS ftc::goals fmt::fmt)
ftc_add_test(goals_goal_test SOURCES goal_test.cc LIBS ftc::goals ftc::multicopter)
