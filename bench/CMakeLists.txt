# Benchmarks: programs that print "name: value" lines; they are not tests.
add_subdirectory(engine)
add_subdirectory(flux)
if(GRANCLOCK_WITH_RENDER)
  add_subdirectory(render)
  add_subdirectory(video)
  add_subdirectory(accuracy) # its figures need Cairo, its control still needs GL
endif()
