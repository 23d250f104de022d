# Plots of a design (synth/report/plots.h) and `ftcsynth evaluate --report DIR`.
ftc_add_test(report_plots_test SOURCES plots_test.cc LIBS ftc::plots ftc::config)
target_compile_definitions(report_plots_test PRIVATE FTCSYNTH_EXE="$<TARGET_FILE:ftcsynth>")
add_dependencies(report_plots_test ftcsynth)
