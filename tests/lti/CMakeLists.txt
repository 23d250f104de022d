ftc_add_test(lti_state_space_test SOURCES state_space_test.cc LIBS ftc::lti)
ftc_add_test(lti_interconnect_test SOURCES interconnect_test.cc LIBS ftc::lti)
ftc_add_test(lti_frequency_response_test SOURCES frequency_response_test.cc LIBS ftc::lti)
ftc_add_test(lti_hinf_norm_test SOURCES hinf_norm_test.cc LIBS ftc::lti)
ftc_add_test(lti_poles_test SOURCES poles_test.cc LIBS ftc::lti)
ftc_add_test(lti_lyapunov_test SOURCES lyapunov_test.cc LIBS ftc::lti)
ftc_add_test(lti_pole_placement_test SOURCES pole_placement_test.cc LIBS ftc::lti)
ftc_add_test(lti_step_response_test SOURCES step_response_test.cc LIBS ftc::lti)
ftc_add_test(lti_margins_test SOURCES margins_test.cc LIBS ftc::lti)
# Comparison with GNU Octave's control package (SLICOT) on random systems; the reference
# numbers are committed in tests/lti/reference/, made by tests/lti/reference/make_reference.m.
# About 300 cases share the parse of a 1.2 MB JSON file: one ctest (0.8 s) rather than one
# process per case (0.6 s each); a failure still names the case in the output.
ftc_add_test(lti_octave_reference_test ONE_CTEST SOURCES octave_reference_test.cc
             LIBS ftc::lti yaml-cpp)
ftc_add_test(lti_minimal_realization_test SOURCES minimal_realization_test.cc LIBS ftc::lti)

# The stress systems, shared by the stress test and the SLICOT reference generator.
add_library(ftc_lti_stress_systems STATIC hinf_stress_systems.cc)
target_include_directories(ftc_lti_stress_systems PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ftc_lti_stress_systems PUBLIC ftc::lti PRIVATE ftc_warnings)
ftc_add_test(lti_hinf_stress_test SOURCES hinf_stress_test.cc LIBS ftc_lti_stress_systems)
ftc_add_test(lti_sparse_frequency_response_test SOURCES sparse_frequency_response_test.cc LIBS ftc::lti)

# tests/lti/reference/make_hinf_reference.sh: SLICOT AB13DD on the stress systems. Defined only
# when libslicot is found and never built by default (EXCLUDE_FROM_ALL): no test needs SLICOT.
find_library(FTC_SLICOT_LIBRARY slicot)
find_library(FTC_LAPACK_LIBRARY lapack)
find_library(FTC_BLAS_LIBRARY blas)
if(FTC_SLICOT_LIBRARY AND FTC_LAPACK_LIBRARY AND FTC_BLAS_LIBRARY)
  add_executable(lti_slicot_hinf_reference EXCLUDE_FROM_ALL reference/slicot_hinf.cc)
  target_link_libraries(lti_slicot_hinf_reference PRIVATE ftc_lti_stress_systems
                        ${FTC_SLICOT_LIBRARY} ${FTC_LAPACK_LIBRARY} ${FTC_BLAS_LIBRARY} ftc_warnings)
endif()
ftc_add_test(lti_sparse_eigs_test SOURCES sparse_eigs_test.cc LIBS ftc::lti)
