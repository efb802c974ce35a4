granclock_add_test(test_engine
  SOURCES test_polynomial.cpp test_collisions.cpp test_single_ball.cpp test_invariants.cpp
          test_statistics.cpp test_reproducibility.cpp test_populations.cpp
          test_period.cpp test_calendar.cpp test_slot_lists.cpp test_sinusoidal_floor.cpp
          test_triangle_floor.cpp
          test_hole_flux.cpp test_gas_profiles.cpp
  LIBS granclock_engine granclock_scene granclock_analysis
  LABELS unit)
target_include_directories(test_engine PRIVATE ${PROJECT_SOURCE_DIR}/sim/engine/src)
granclock_add_test(test_scene SOURCES test_scene.cpp test_scene_keys.cpp test_nearest_word.cpp LIBS granclock_scene granclock_engine LABELS unit)
granclock_add_test(test_drives SOURCES test_drives.cpp LIBS granclock_drive LABELS unit)
granclock_add_test(test_extreme SOURCES test_extreme.cpp
  LIBS granclock_engine granclock_scene LABELS unit)
granclock_add_test(test_batch_means SOURCES test_batch_means.cpp LIBS granclock_analysis LABELS unit)
