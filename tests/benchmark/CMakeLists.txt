ftc_add_test(benchmark_sof_test SOURCES sof_test.cc LIBS ftc::benchmark)
