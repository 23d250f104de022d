# The multicopter design problem (loops x fault levels x requirements) and its evaluation.
add_library(ftc_design
  design_problem.cc
  evaluation.cc
  synthesis.cc
  synthesis_stability.cc
)
add_library(ftc::design ALIAS ftc_design)
target_include_directories(ftc_design PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_design PUBLIC cxx_std_20)
target_link_libraries(ftc_design PUBLIC ftc::config ftc::goals ftc::control ftc::multicopter ftc::tuner
                      PRIVATE fmt::fmt ftc_warnings)
