# Tests of granclock_flux and of the `granclock model` command line.
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)

# `granclock model` on its own (the full program links every library).
add_executable(granclock_model_cli model_cli_main.cpp ${PROJECT_SOURCE_DIR}/sim/cli/cmd_model.cpp)
target_include_directories(granclock_model_cli PRIVATE ${PROJECT_SOURCE_DIR}/sim/cli)
target_link_libraries(granclock_model_cli PRIVATE granclock_flux granclock_scene granclock_files CLI11::CLI11)
granclock_warnings(granclock_model_cli)

granclock_add_test(flux_tests
  SOURCES test_model.cpp test_paper.cpp test_extremes.cpp test_files.cpp test_cli.cpp
  LIBS granclock_flux granclock_scene HDF5::HDF5
  LABELS unit)
add_dependencies(flux_tests granclock_model_cli)
target_compile_definitions(flux_tests PRIVATE
  GRANCLOCK_MODEL_CLI="$<TARGET_FILE:granclock_model_cli>")
