# Benchmark of granclock_flux lands here.
