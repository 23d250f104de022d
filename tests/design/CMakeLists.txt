ftc_add_test(design_evaluation_test SOURCES evaluation_test.cc LIBS ftc::design ftc::config)
ftc_add_test(design_synthesis_stability_test SOURCES synthesis_stability_test.cc
             LIBS ftc::design ftc::config)
ftc_add_test(design_paper_tables_test SOURCES paper_tables_test.cc LIBS ftc::design ftc::config)
ftc_add_test(design_robust_test SOURCES robust_test.cc LIBS ftc::design ftc::config)
ftc_add_test(design_free_gains_test SOURCES free_gains_test.cc LIBS ftc::design ftc::config)
