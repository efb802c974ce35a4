# Tests of granclock_run: the loop, the samplers and whole runs into files (no rendering).
granclock_add_test(run_tests
  SOURCES test_run_loop.cpp test_run.cpp
  LIBS granclock_run granclock_scene
  LABELS unit)
