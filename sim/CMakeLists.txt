# sim/: nonlinear 6-DOF plant, scenarios and the closed loop with the runtime controller
# (README.md in this folder). Depends on the runtime, on io (YAML, JSON) and on the plot writer
# (plot/plot_writer.h, ftc::plot_writer: PLplot, no Eigen) for the plots of a run.
add_library(ftc_sim plant.cc scenario.cc run.cc run_values.cc run_plots.cc airframes.cc campaign.cc
            fault_set.cc)
add_library(ftc::sim ALIAS ftc_sim)
target_include_directories(ftc_sim PUBLIC ${PROJECT_SOURCE_DIR})

# The airframe registry (airframes.cc) is every header in generated/: a header's file stem is
# its config name and its namespace under ftc_generated. Re-globbed at every build, so a header
# written by `ftcsynth --config` is flown by the next build of ftcsim without any C++ edit.
file(GLOB ftc_sim_generated_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/generated/*.hpp)
list(SORT ftc_sim_generated_headers)
set(ftc_sim_registry "// Written by sim/CMakeLists.txt from generated/*.hpp: do not edit.\n")
string(APPEND ftc_sim_registry "#ifdef FTC_SIM_REGISTRY_INCLUDES\n")
foreach(header ${ftc_sim_generated_headers})
  get_filename_component(stem ${header} NAME_WE)
  if(NOT stem MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "generated/${stem}.hpp: the file stem must be a C++ identifier "
                        "(it is the header's namespace)")
  endif()
  string(APPEND ftc_sim_registry "#include \"generated/${stem}.hpp\"\n")
endforeach()
string(APPEND ftc_sim_registry "#else\n")
foreach(header ${ftc_sim_generated_headers})
  get_filename_component(stem ${header} NAME_WE)
  string(APPEND ftc_sim_registry "FTC_SIM_AIRFRAME(${stem}),\n")
endforeach()
string(APPEND ftc_sim_registry "#endif\n")
# Rewritten only when the list changes, so an unchanged registry does not rebuild airframes.cc.
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/airframe_registry.inc
     CONTENT "${ftc_sim_registry}" @ONLY)
target_include_directories(ftc_sim PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_compile_features(ftc_sim PUBLIC cxx_std_20)
target_link_libraries(ftc_sim PUBLIC ftc::runtime ftc::io ftc::plot_writer PRIVATE ftc_warnings)

add_executable(ftcsim ftcsim_main.cc)
target_link_libraries(ftcsim PRIVATE ftc::sim CLI11::CLI11 ftc_warnings)
set_target_properties(ftcsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
