# Runtime benchmarks: one full control step and the TSKF update, built as an embedded target
# would be (no exceptions, no RTTI).
add_executable(bench_runtime runtime_bench.cc)
target_link_libraries(bench_runtime PRIVATE ftc::runtime benchmark::benchmark)
target_include_directories(bench_runtime PRIVATE ${PROJECT_SOURCE_DIR}/tests/runtime)
target_compile_options(bench_runtime PRIVATE ${FTC_RUNTIME_STRICT_FLAGS})
