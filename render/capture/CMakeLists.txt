# Pictures of a run as samplers of the run loop (stills, live and stored movies).
add_library(granclock_capture src/capture.cpp src/movie_recorder.cpp)
target_include_directories(granclock_capture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_capture PUBLIC granclock_run granclock_render granclock_video
                                        PRIVATE granclock_analysis)
granclock_warnings(granclock_capture)
