ftc_add_test(tuner_test SOURCES tuner_test.cc LIBS ftc::tuner)
