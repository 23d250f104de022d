# sim/: nonlinear 6-DOF plant, scenarios and the closed loop with the runtime controller
# (README.md in this folder). Depends on the runtime, on io (YAML, JSON) and on the plot writer
# (synth/plot/plot_writer.h, ftc::plot_writer: PLplot, no Eigen) for the plots of a run, and on
# synth/parallel (ParallelFor, header-only) for the campaign.
ftc_add_library(sim plant.cc scenario.cc run.cc run_values.cc run_plots.cc airframes.cc campaign.cc
                fault_set.cc)

# The airframe registry (airframes.cc) is every header of generated/manifest.txt
# (ftc_generated_headers): a header's name is its config name and its namespace under
# ftc_generated. A header added to the manifest is flown by the next build of ftcsim without any
# C++ edit.
ftc_generated_headers(ftc_sim_generated ${PROJECT_SOURCE_DIR})
set(ftc_sim_registry "// Written by sim/CMakeLists.txt from generated/manifest.txt: do not edit.\n")
string(APPEND ftc_sim_registry "#ifdef FTC_SIM_REGISTRY_INCLUDES\n")
foreach(stem ${ftc_sim_generated_NAMES})
  string(APPEND ftc_sim_registry "#include \"generated/${stem}.hpp\"\n")
endforeach()
string(APPEND ftc_sim_registry "#else\n")
foreach(stem ${ftc_sim_generated_NAMES})
  string(APPEND ftc_sim_registry "FTC_SIM_AIRFRAME(${stem}),\n")
endforeach()
string(APPEND ftc_sim_registry "#endif\n")
# Rewritten only when the list changes, so an unchanged registry does not rebuild airframes.cc.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/airframe_registry.inc
     CONTENT "${ftc_sim_registry}" @ONLY)
target_include_directories(ftc_sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(ftc_sim PUBLIC ftc::runtime ftc::io ftc::plot_writer PRIVATE ftc::parallel)

add_executable(ftcsim ftcsim_main.cc)
target_link_libraries(ftcsim PRIVATE ftc::sim CLI11::CLI11 ftc_warnings)
set_target_properties(ftcsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
