# Tests of granclock_sweep: sweep files into points, the replicas' majority state, the
# outcomes' JSON schema, and the executors (the worker pool runs the built program).
granclock_add_test(sweep_tests
  SOURCES test_sweep.cpp test_sweep_results.cpp test_sweep_continuation.cpp
          test_population_json.cpp test_sweep_executors.cpp
  LIBS granclock_sweep
  LABELS unit)
target_compile_definitions(sweep_tests PRIVATE GRANCLOCK_EXE="$<TARGET_FILE:granclock>")
add_dependencies(sweep_tests granclock)
