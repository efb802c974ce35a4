# Sweeps: sweep files read into points, each point's run and outcome, the results table,
# and the two executors that run the points: worker processes here, or a Slurm job array.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(granclock_sweep src/sweep_file.cpp src/sweep_results.cpp src/sweep_point.cpp
                           src/sweep_continuation.cpp src/sweep_workers.cpp src/sweep_slurm.cpp)
target_include_directories(granclock_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_sweep PUBLIC granclock_analysis
                                      PRIVATE granclock_scene granclock_run granclock_runfile
                                              granclock_files granclock_hdf5 granclock_interrupt
                                              tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(granclock_sweep PRIVATE GRANCLOCK_VERSION="${PROJECT_VERSION}")
granclock_warnings(granclock_sweep)
