# Renderer speed: frames per second and the time of a 4K still; writes a POV-Ray scene
# of the same frame for compare_povray.sh. --accuracy: anti-aliasing error against draw
# time on a frame of the default scene.
add_executable(render_bench render_bench.cpp povray_scene.cpp)
target_link_libraries(render_bench PRIVATE granclock_render granclock_plot granclock_engine
                                           granclock_scene granclock_files)
target_link_libraries(render_bench PRIVATE granclock_bench_timing)
granclock_warnings(render_bench)
