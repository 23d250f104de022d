ftc_add_test(benchmark_sof_test SOURCES sof_test.cc LIBS ftc::benchmark)
ftc_add_test(benchmark_sparse_lft_plant_test SOURCES sparse_lft_plant_test.cc LIBS ftc::benchmark)
ftc_add_test(benchmark_sparse_sof_test SOURCES sparse_sof_test.cc LIBS ftc::benchmark)
ftc_add_test(benchmark_heat_plant_test SOURCES heat_plant_test.cc LIBS ftc::benchmark)
