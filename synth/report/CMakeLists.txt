# Human- and machine-readable reports of designs and evaluations.
ftc_add_library(report evaluation_report.cc)
target_link_libraries(ftc_report PUBLIC ftc::design ftc::io fmt::fmt)

# Plots of a design (`ftcsynth --report DIR`).
ftc_add_library(plots plots.cc)
target_link_libraries(ftc_plots PUBLIC ftc::plot_writer ftc::design ftc::goals ftc::lti
                      ftc::multicopter ftc::io fmt::fmt)
