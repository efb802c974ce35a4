add_library(granclock_image INTERFACE)
target_include_directories(granclock_image INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

# PNG files of Images (stills, strips, check-frame references and difference images).
find_package(PNG REQUIRED)
add_library(granclock_png src/png.cpp)
target_include_directories(granclock_png PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_png PUBLIC granclock_image granclock_system
                                    PRIVATE granclock_files PNG::PNG)
granclock_warnings(granclock_png)
