# The paper's figures made from the simulator's, the flux model's and a sweep's data: the
# conversions into the plot library's inputs and the figure sets of `granclock plot`.
add_library(granclock_figures src/figures.cpp src/sweep_figures.cpp)
target_include_directories(granclock_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_figures PUBLIC granclock_plot granclock_flux granclock_sweep
                                                granclock_system)
granclock_warnings(granclock_figures)
