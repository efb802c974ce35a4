# Tests of granclock_plot and granclock_video, on synthetic frames and count series.
granclock_add_test(test_plot SOURCES test_plot.cpp test_phase_plot.cpp test_loglog_plot.cpp
  test_paper_plots.cpp
  LIBS granclock_plot granclock_png LABELS unit)
granclock_add_test(test_video
  SOURCES test_movie_writer.cpp test_movie_settings.cpp test_movie_frame.cpp test_pipeline.cpp
  LIBS granclock_video LABELS unit)
# Tests of granclock_figures: the conversions and the figures written as PNG; the model's
# scenes read as the program reads them (granclock/model_scene.hpp).
granclock_add_test(test_figures SOURCES test_figures.cpp
  LIBS granclock_figures granclock_png LABELS unit)
