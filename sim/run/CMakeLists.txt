# The run loop every command shares: trajectories, samplers, and a run of a scene into
# its run file. Builds without rendering.
add_library(granclock_run src/run_loop.cpp src/trajectories.cpp src/samplers.cpp src/run.cpp)
target_include_directories(granclock_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_run PUBLIC granclock_engine granclock_runfile PRIVATE granclock_files)
granclock_warnings(granclock_run)
