# granclock_render: OSMesa off-screen renderer of frames, stills, strips, frame checks.
# It links libOSMesa alone: adding libGL as well makes the gl* entry points resolve to
# the GLX dispatch, and OSMesa then silently draws nothing (see src/gl_functions.hpp).
find_package(PkgConfig REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET pangocairo)

add_library(granclock_render src/camera.cpp src/colours.cpp src/gl_context.cpp src/renderer.cpp
                             src/strip.cpp src/frame_check.cpp src/render_scene.cpp
                             src/cairo_canvas.cpp src/frame_key.cpp)
target_include_directories(granclock_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(granclock_render
  PUBLIC granclock_system granclock_scene granclock_image granclock_png
  PRIVATE PkgConfig::OSMESA PkgConfig::PANGOCAIRO Eigen3::Eigen)
granclock_warnings(granclock_render)
