# The airframe as data (mass, inertia, rotor layout, limits, MRAC parameters) and what follows
# from it: B_CA (eq. 4), its pseudo-inverse (eq. 5), LAE -> LVE (eqs. 11-12 generalised),
# Upsilon_0 (eq. 7), the physical checks, and the MRAC model (eqs. 18-21, Lyapunov P).
ftc_add_library(airframe
  airframe.cc
  rotor_geometry.cc
  control_allocation.cc
  pseudo_inverse.cc
  lae_to_lve.cc
  airframe_checks.cc
  airframe_derived.cc
  mrac_model.cc
)
target_link_libraries(ftc_airframe PUBLIC ftc::control ftc::lti Eigen3::Eigen)
