# The multicopter design problem (loops x fault levels x requirements) and its evaluation,
# and the robust rounds over airframe parameter points (NLopt's derivative-free search).
find_package(NLopt REQUIRED CONFIG)
ftc_add_library(design
  design_problem.cc
  evaluation.cc
  robust.cc
  synthesis.cc
  synthesis_stability.cc
)
target_link_libraries(ftc_design PUBLIC ftc::config ftc::goals ftc::control ftc::multicopter ftc::tuner
                      PRIVATE ${NLOPT_LIBRARIES} fmt::fmt)
