# Benchmark of granclock_render lands here.
