# Human- and machine-readable reports of designs and evaluations.
add_library(ftc_report evaluation_report.cc)
add_library(ftc::report ALIAS ftc_report)
target_include_directories(ftc_report PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_report PUBLIC cxx_std_20)
target_link_libraries(ftc_report PUBLIC ftc::design ftc::io fmt::fmt PRIVATE ftc_warnings)

# The figure description and its PLplot rendering (PNG and SVG): PLplot (pngcairo and svg
# devices) is called only from plot_writer.cc. Its own small library, so that sim/ (ftcsim's
# run plots) can use it without depending on the synthesis libraries. Found with pkg-config:
# Debian's plplotConfig.cmake includes the exports of every PLplot binding (Tcl, Ada, ...) and
# fails unless all of them are installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(ftc_plot_writer plot_writer.cc)
add_library(ftc::plot_writer ALIAS ftc_plot_writer)
target_include_directories(ftc_plot_writer PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_plot_writer PUBLIC cxx_std_20)
target_link_libraries(ftc_plot_writer PUBLIC ftc::io PRIVATE PkgConfig::PLPLOT ftc_warnings)

# Plots of a design (`ftcsynth --report DIR`).
add_library(ftc_plots plots.cc)
add_library(ftc::plots ALIAS ftc_plots)
target_include_directories(ftc_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_plots PUBLIC cxx_std_20)
target_link_libraries(ftc_plots PUBLIC ftc::plot_writer ftc::design ftc::goals ftc::lti
                      ftc::multicopter ftc::io fmt::fmt PRIVATE ftc_warnings)
