# sim/ tests: the plant against independent calculations, scenario loading, the ftcsim CLI and
# the closed-loop verification of the paper's cases (all fast: well under 60 s together).
ftc_add_test(sim_test SOURCES plant_test.cc scenario_test.cc verification_test.cc cli_test.cc
             yaw_test.cc beyond_test.cc campaign_test.cc gamma2_study_test.cc
             LIBS ftc::sim)
target_compile_definitions(sim_test PRIVATE FTCSIM_EXE="$<TARGET_FILE:ftcsim>")
add_dependencies(sim_test ftcsim)

# The figures of a run (sim/run_plots.h): content against the log, and the PNG/SVG files.
ftc_add_test(sim_plots_test SOURCES run_plots_test.cc LIBS ftc::sim)

# Flight as the judge: each committed tuned header against the paper's gains on the
# verification fault set (sim/fault_set.h), one ctest per airframe (about 1 s each).
ftc_add_test(sim_flight_acceptance_test SOURCES flight_acceptance_test.cc LIBS ftc::sim)

# Airframe values flown without a compiled header, against the committed headers.
ftc_add_test(sim_airframe_values_test SOURCES airframe_values_test.cc LIBS ftc::sim)
