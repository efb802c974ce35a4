# Tests of granclock_render and granclock_png.
add_library(granclock_golden_frames STATIC golden_frames.cpp)
target_link_libraries(granclock_golden_frames PUBLIC granclock_render)
target_compile_definitions(granclock_golden_frames PRIVATE GRANCLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
granclock_warnings(granclock_golden_frames)

# No OpenGL: camera and projection, colours, scene keys, PNG files.
granclock_add_test(test_render_math
  SOURCES test_camera.cpp test_colours.cpp test_png.cpp
  LIBS granclock_render LABELS unit)

# Through OSMesa (llvmpipe): pictures, determinism, golden frames, check-frame. Not
# "unit": they pass under ASan/UBSan, but LeakSanitizer reports the caches that
# libOSMesa and fontconfig never free (no frame of ours in those reports).
granclock_add_test(test_render_gl
  SOURCES test_renderer.cpp test_frame_check.cpp test_golden.cpp test_stills.cpp
  LIBS granclock_golden_frames LABELS render)

add_executable(render_golden render_golden.cpp)
target_link_libraries(render_golden PRIVATE granclock_golden_frames)
granclock_warnings(render_golden)
