ftc_add_test(multicopter_loop_model_test SOURCES loop_model_test.cc LIBS ftc::multicopter)
