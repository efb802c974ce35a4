# End-to-end movie speed and the CPU time of each stage (1920x1080, x264 veryfast): the
# default scene simulated, rendered, plotted and encoded, live through the program's own
# MovieRecorder (granclock_capture), and the PNG + ffmpeg route beside it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BENCH_CAIRO REQUIRED IMPORTED_TARGET cairo)
# libavfilter: the SSIM of the encoder quality table (frame_ssim.hpp).
pkg_check_modules(BENCH_AVFILTER REQUIRED IMPORTED_TARGET libavfilter libavutil)
add_executable(bench_movie bench_movie.cpp frame_ssim.cpp)
target_link_libraries(bench_movie PRIVATE granclock_capture granclock_engine granclock_scene granclock_files
                                          PkgConfig::BENCH_CAIRO PkgConfig::BENCH_AVFILTER)
target_link_libraries(bench_movie PRIVATE granclock_bench_timing)
granclock_warnings(bench_movie)
