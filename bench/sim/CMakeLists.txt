# Simulator benchmark: 20 s scenarios at 1 kHz, controller in the loop, log in memory.
add_executable(bench_sim sim_bench.cc)
target_link_libraries(bench_sim PRIVATE ftc::sim benchmark::benchmark ftc_warnings)
target_compile_definitions(bench_sim PRIVATE FTC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
