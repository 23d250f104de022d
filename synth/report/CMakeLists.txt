# Human- and machine-readable reports of designs and evaluations.
add_library(ftc_report evaluation_report.cc)
add_library(ftc::report ALIAS ftc_report)
target_include_directories(ftc_report PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_report PUBLIC cxx_std_20)
target_link_libraries(ftc_report PUBLIC ftc::design ftc::io fmt::fmt PRIVATE ftc_warnings)

# Plots of a design (`ftcsynth --report DIR`).
add_library(ftc_plots plots.cc)
add_library(ftc::plots ALIAS ftc_plots)
target_include_directories(ftc_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_plots PUBLIC cxx_std_20)
target_link_libraries(ftc_plots PUBLIC ftc::plot_writer ftc::design ftc::goals ftc::lti
                      ftc::multicopter ftc::io fmt::fmt PRIVATE ftc_warnings)
