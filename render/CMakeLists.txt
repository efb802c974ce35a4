# Drawing: one library per concern, each with a small public header.
add_subdirectory(image)  # the RGBA Image type shared by the three below
add_subdirectory(gl)     # OSMesa off-screen renderer of frames (granclock_render)
add_subdirectory(plot)   # Cairo/Pango plots: count series, flow diagrams, orbits (granclock_plot)
add_subdirectory(figures) # the paper's figures from run, model and sweep data (granclock_figures)
add_subdirectory(video)  # FFmpeg movie encoder and frame layout (granclock_video)
add_subdirectory(capture) # stills and movies as samplers of the run loop (granclock_capture)
