find_package(nlohmann_json REQUIRED)
# Integration tests of the granclock program: they run the built executable on the CI
# scene and read what it wrote with the project's own readers.
granclock_add_test(cli_tests
  SOURCES test_run.cpp test_media.cpp test_errors.cpp test_sweep.cpp cli_support.cpp sweep_support.cpp
  LIBS granclock_runfile granclock_video nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(cli_tests PRIVATE GRANCLOCK_EXE="$<TARGET_FILE:granclock>")
add_dependencies(cli_tests granclock)
