# Benchmarks: programs that print "name: value" lines; they are not tests.
# bench_timing.hpp and bench_args.hpp (every benchmark's --help and refusal of unknown
# arguments, with CLI11).
find_package(CLI11 REQUIRED)
add_library(granclock_bench_timing INTERFACE)
target_include_directories(granclock_bench_timing INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granclock_bench_timing INTERFACE CLI11::CLI11)
add_subdirectory(engine)
add_subdirectory(flux)
if(GRANCLOCK_WITH_RENDER)
  add_subdirectory(render)
  add_subdirectory(video)
  add_subdirectory(accuracy) # its figures need Cairo, its control still needs GL
endif()

# Every benchmark takes --help and refuses an unknown argument (check_arguments.cmake).
if(GRANCLOCK_TESTS)
  set(benchmarks engine_bench bench_flux)
  if(GRANCLOCK_WITH_RENDER)
    list(APPEND benchmarks render_bench bench_movie sim_accuracy)
  endif()
  foreach(benchmark IN LISTS benchmarks)
    add_test(NAME ${benchmark}_arguments
             COMMAND ${CMAKE_COMMAND} -D PROGRAM=$<TARGET_FILE:${benchmark}> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_arguments.cmake)
    set_tests_properties(${benchmark}_arguments PROPERTIES LABELS bench)
  endforeach()
endif()
