find_package(nlohmann_json REQUIRED)
# Integration tests of the granclock program: they run the built executable on the CI
# scene and read what it wrote with the project's own readers.
find_package(nlohmann_json REQUIRED)
granclock_add_test(cli_tests
  SOURCES test_run.cpp test_media.cpp test_errors.cpp test_faults.cpp test_flux.cpp
          test_sweep.cpp test_analyze.cpp test_movie_plan.cpp test_messages.cpp
          cli_support.cpp sweep_support.cpp
  LIBS granclock_runfile granclock_video granclock_png nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(cli_tests PRIVATE GRANCLOCK_EXE="$<TARGET_FILE:granclock>")
add_dependencies(cli_tests granclock)

# The sweep as a Slurm job array, against a real single-node Slurm that .ci/slurm-up
# starts before these tests and .ci/slurm-down stops after them (root, slurm-wlm, munge).
set(slurm_dir ${CMAKE_BINARY_DIR}/slurm)
add_test(NAME slurm_up COMMAND ${PROJECT_SOURCE_DIR}/.ci/slurm-up ${slurm_dir})
add_test(NAME slurm_down COMMAND ${PROJECT_SOURCE_DIR}/.ci/slurm-down ${slurm_dir})
set_tests_properties(slurm_up PROPERTIES FIXTURES_SETUP slurm LABELS slurm)
set_tests_properties(slurm_down PROPERTIES FIXTURES_CLEANUP slurm LABELS slurm)
granclock_add_test(slurm_tests
  SOURCES test_slurm.cpp cli_support.cpp sweep_support.cpp
  LIBS granclock_runfile
  LABELS slurm
  PROPERTIES FIXTURES_REQUIRED slurm ENVIRONMENT SLURM_CONF=${slurm_dir}/slurm.conf)
target_compile_definitions(slurm_tests PRIVATE GRANCLOCK_EXE="$<TARGET_FILE:granclock>")
add_dependencies(slurm_tests granclock)

# media/ against what the program draws today (bench/make-media.sh makes them again).
granclock_add_test(media_tests
  SOURCES test_committed_media.cpp cli_support.cpp
  LIBS granclock_png granclock_render
  LABELS media)
target_compile_definitions(media_tests PRIVATE GRANCLOCK_EXE="$<TARGET_FILE:granclock>")
add_dependencies(media_tests granclock)
