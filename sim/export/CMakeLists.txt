# A run's frames for other tools: extended XYZ, H5MD and XDMF (docs/export.md).
add_library(granclock_export src/export.cpp)
target_include_directories(granclock_export PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_export PUBLIC granclock_runfile PRIVATE granclock_hdf5
                                                                        granclock_files)
granclock_warnings(granclock_export)
