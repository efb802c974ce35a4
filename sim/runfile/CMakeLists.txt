# HDF5 run files: parameters, counts, energies, frames, checkpoints.
add_library(granclock_runfile src/run_layout.cpp src/run_writer.cpp src/run_reader.cpp)
target_include_directories(granclock_runfile PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The engine's plain types (EngineState, Counts, Energy, EventStats) are in
# granclock_system: a run file is read and written without the engine.
target_link_libraries(granclock_runfile PUBLIC granclock_scene granclock_system
                                        PRIVATE granclock_hdf5 granclock_files)
granclock_warnings(granclock_runfile)

if(GRANCLOCK_BENCH)
  add_subdirectory(bench)
endif()
