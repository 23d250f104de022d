# synth/parallel: ParallelFor (every index once, the lowest failing index's exception, the
# thread budget under nesting).
ftc_add_test(parallel_for_test SOURCES parallel_for_test.cc LIBS ftc::parallel)
