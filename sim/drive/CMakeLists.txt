# The drives' descriptions, below both the scene reader and the engine.
add_library(granclock_drive src/drive_table.cpp)
target_include_directories(granclock_drive PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_drive PUBLIC granclock_system)
granclock_warnings(granclock_drive)
