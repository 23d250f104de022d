ftc_add_test(design_evaluation_test SOURCES evaluation_test.cc LIBS ftc::design ftc::config)
