# FFmpeg movie encoder (libavcodec, libavformat, libswscale), the movie frame layout and
# the simulate/render/encode pipeline.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
pkg_check_modules(GLIB REQUIRED IMPORTED_TARGET glib-2.0)
add_library(granclock_video src/ffmpeg.cpp src/movie_settings.cpp src/movie_writer.cpp
                            src/movie_reader.cpp src/movie_frame.cpp src/movie_pipeline.cpp)
target_include_directories(granclock_video PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_video PUBLIC granclock_image granclock_plot granclock_scene granclock_interrupt
                                      Threads::Threads
                                      PRIVATE granclock_files PkgConfig::FFMPEG PkgConfig::GLIB)
granclock_warnings(granclock_video)
