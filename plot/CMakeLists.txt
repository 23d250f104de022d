# plot/: the figure description and its PLplot rendering (PNG and SVG), used by synth/report
# (the design plots) and sim/ (the run plots). Below both: plain data at its boundary, no Eigen,
# no lti; its one project dependency is io::InputError (ftc::input_error, standard library
# only). PLplot (pngcairo and svg devices) is called only from plot_writer.cc. Found with
# pkg-config: Debian's plplotConfig.cmake includes the exports of every PLplot binding (Tcl,
# Ada, ...) and fails unless all of them are installed.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(ftc_plot_writer plot_writer.cc)
add_library(ftc::plot_writer ALIAS ftc_plot_writer)
target_include_directories(ftc_plot_writer PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_plot_writer PUBLIC cxx_std_20)
target_link_libraries(ftc_plot_writer PUBLIC ftc::input_error PRIVATE PkgConfig::PLPLOT ftc_warnings)
