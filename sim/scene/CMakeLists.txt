find_package(tomlplusplus REQUIRED)
add_library(granclock_scene src/scene_reader.cpp src/scene.cpp src/scene_keys.cpp src/nearest_word.cpp)
target_include_directories(granclock_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The drive table names the [drive] keys each drive reads.
target_link_libraries(granclock_scene PUBLIC granclock_system granclock_drive
                                      PRIVATE granclock_files tomlplusplus::tomlplusplus)
granclock_warnings(granclock_scene)
