# The structured multi-model tuner: epigraph form over frequency grids, NLopt (SLSQP) and
# Ipopt inner solvers, certification with exact norms, grid refinement, parallel starts.
# Debian ships two configs (nlopt, nlopt_cxx); either defines NLOPT_LIBRARIES and nlopt.hpp
# only wraps the C API.
find_package(NLopt REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
ftc_add_library(tuner
  epigraph.cc
  inner_solver.cc
  nonsmooth_bfgs.cc
  stabilise.cc
  tuner.cc
)
target_link_libraries(ftc_tuner PUBLIC ftc::goals ftc::control ftc::parallel Threads::Threads
                      PRIVATE ${NLOPT_LIBRARIES} PkgConfig::IPOPT fmt::fmt)
