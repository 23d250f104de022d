ftc_add_test(control_gain_surface_test SOURCES gain_surface_test.cc LIBS ftc::control)
