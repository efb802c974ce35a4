# Benchmark of granclock_video lands here.
