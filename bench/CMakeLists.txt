# Benchmarks are added by the performance work; this folder holds them.
