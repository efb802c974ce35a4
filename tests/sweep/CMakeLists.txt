# Tests of granclock_sweep: sweep files into points, and the replicas' majority state.
granclock_add_test(sweep_tests
  SOURCES test_sweep.cpp test_sweep_results.cpp test_sweep_continuation.cpp
  LIBS granclock_sweep
  LABELS unit)
