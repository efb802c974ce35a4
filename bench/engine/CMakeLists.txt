# Benchmark of granclock_engine lands here.
