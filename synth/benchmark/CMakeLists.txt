# Benchmarks of the tuner on standard problems: COMPleib plants in LFT form (loader) and
# static-output-feedback / fixed-order H-infinity synthesis with tuner::Tune (HIFOO's problem).
ftc_add_library(benchmark
  coo_matrix.cc
  lft_plant.cc
  sparse_lft_plant.cc
  sof.cc
  sparse_sof.cc
  heat_plant.cc
  gain_file.cc
  reference_results.cc
)
target_link_libraries(ftc_benchmark PUBLIC ftc::tuner ftc::goals ftc::io ftc::lti Threads::Threads
                      PRIVATE fmt::fmt ftc::version)
