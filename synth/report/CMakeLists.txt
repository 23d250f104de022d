# Human- and machine-readable reports of designs and evaluations.
ftc_add_library(report evaluation_report.cc)
target_link_libraries(ftc_report PUBLIC ftc::design ftc::io fmt::fmt)

# The figure description and its PLplot rendering (PNG and SVG): PLplot (pngcairo and svg
# devices) is called only from plot_writer.cc. Its own small library, so that sim/ (ftcsim's
# run plots) can use it without depending on the synthesis libraries. Found with pkg-config:
# Debian's plplotConfig.cmake includes the exports of every PLplot binding (Tcl, Ada, ...) and
# fails unless all of them are installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
ftc_add_library(plot_writer plot_writer.cc)
target_link_libraries(ftc_plot_writer PUBLIC ftc::io PRIVATE PkgConfig::PLPLOT)

# Plots of a design (`ftcsynth --report DIR`).
ftc_add_library(plots plots.cc)
target_link_libraries(ftc_plots PUBLIC ftc::plot_writer ftc::design ftc::goals ftc::lti
                      ftc::multicopter ftc::io fmt::fmt)
