find_package(CLI11 REQUIRED)
add_executable(sim_accuracy sim_accuracy.cpp convergence.cpp numerics.cpp leave_out.cpp)
target_link_libraries(sim_accuracy PRIVATE granclock_engine granclock_scene granclock_analysis
                                           granclock_run granclock_runfile granclock_capture
                                           granclock_plot CLI11::CLI11)
target_link_libraries(sim_accuracy PRIVATE granclock_bench_timing)
granclock_warnings(sim_accuracy)
