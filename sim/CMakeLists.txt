# sim/: nonlinear 6-DOF plant, scenarios and the closed loop with the runtime controller
# (README.md in this folder). Depends on the runtime and on io (YAML, JSON) only.
add_library(ftc_sim plant.cc scenario.cc run.cc airframes.cc)
add_library(ftc::sim ALIAS ftc_sim)
target_include_directories(ftc_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_sim PUBLIC cxx_std_20)
target_link_libraries(ftc_sim PUBLIC ftc::runtime ftc::io PRIVATE ftc_warnings)

add_executable(ftcsim ftcsim_main.cc)
target_link_libraries(ftcsim PRIVATE ftc::sim CLI11::CLI11 ftc_warnings)
set_target_properties(ftcsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
