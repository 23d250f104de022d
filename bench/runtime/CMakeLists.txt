# runtime benchmarks
