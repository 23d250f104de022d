# synth/plot/: the figure description and its PLplot rendering (PNG and SVG), used by synth/report
# (the design plots) and sim/ (the run plots). Below both: plain data at its boundary, no Eigen,
# no lti; its one project dependency is io::InputError (ftc::input_error, standard library
# only). PLplot (pngcairo and svg devices) is called only from plot_writer.cc. Found with
# pkg-config: Debian's plplotConfig.cmake includes the exports of every PLplot binding (Tcl,
# Ada, ...) and fails unless all of them are installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
ftc_add_library(plot_writer plot_writer.cc)
target_link_libraries(ftc_plot_writer PUBLIC ftc::input_error PRIVATE PkgConfig::PLPLOT)
