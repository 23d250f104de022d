# The structured multi-model tuner: epigraph form over frequency grids, NLopt (SLSQP) and
# Ipopt inner solvers, certification with exact norms, grid refinement, parallel starts.
# Debian ships two configs (nlopt, nlopt_cxx); either defines NLOPT_LIBRARIES and nlopt.hpp
# only wraps the C API.
find_package(NLopt REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
add_library(ftc_tuner
  epigraph.cc
  inner_solver.cc
  nonsmooth_bfgs.cc
  stabilise.cc
  tuner.cc
)
add_library(ftc::tuner ALIAS ftc_tuner)
target_include_directories(ftc_tuner PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_tuner PUBLIC cxx_std_20)
target_link_libraries(ftc_tuner PUBLIC ftc::goals ftc::control ftc::parallel Threads::Threads
                      PRIVATE ${NLOPT_LIBRARIES} PkgConfig::IPOPT fmt::fmt ftc_warnings)
