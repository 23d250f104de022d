# The table "Large sparse plants" of bench/compleib/README.md (sparse H-infinity norms).
add_executable(hf2d_norm_table hf2d_norm_table.cc)
target_link_libraries(hf2d_norm_table PRIVATE ftc::benchmark fmt::fmt ftc_warnings)
target_compile_definitions(hf2d_norm_table PRIVATE FTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
