# Integration tests of the granclock program: they run the built executable on the CI
# scene and read what it wrote with the project's own readers.
find_package(nlohmann_json REQUIRED)
granclock_add_test(cli_tests
  SOURCES test_run.cpp test_media.cpp test_errors.cpp test_faults.cpp test_flux.cpp
          cli_support.cpp
  LIBS granclock_runfile granclock_video granclock_png nlohmann_json::nlohmann_json
  LABELS cli)
target_compile_definitions(cli_tests PRIVATE GRANCLOCK_EXE="$<TARGET_FILE:granclock>")
add_dependencies(cli_tests granclock)
