# Cairo + Pango plots: count series (Fig. 2), orbits (Fig. 4b), flow diagrams (Fig. 3),
# phase diagrams with periods (Fig. 5).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO_PANGO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-svg pangocairo)
add_library(granclock_plot src/axes.cpp src/plots.cpp src/canvas.cpp src/phase_plot.cpp
                           src/loglog_plot.cpp)
target_include_directories(granclock_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_plot PUBLIC granclock_image granclock_system
                                     PRIVATE granclock_files granclock_png PkgConfig::CAIRO_PANGO)
granclock_warnings(granclock_plot)
