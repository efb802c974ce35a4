# Benchmarks: programs that print "name: value" lines; they are not tests.
add_library(granclock_bench_timing INTERFACE) # bench_timing.hpp
target_include_directories(granclock_bench_timing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(engine)
add_subdirectory(flux)
if(GRANCLOCK_WITH_RENDER)
  add_subdirectory(render)
  add_subdirectory(video)
  add_subdirectory(accuracy) # its figures need Cairo, its control still needs GL
endif()
