# ParallelFor (parallel_for.h): a header-only, dependency-free parallel loop with a process-wide
# thread budget, shared by the tuner, the design, the SOF benchmark and the simulator's campaign
# (sim may link it: it depends on nothing but the C++ standard library and the threads library).
add_library(ftc_parallel INTERFACE)
add_library(ftc::parallel ALIAS ftc_parallel)
target_include_directories(ftc_parallel INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_features(ftc_parallel INTERFACE cxx_std_17)
target_link_libraries(ftc_parallel INTERFACE Threads::Threads)
