# Output files written under a temporary name and renamed into place when complete, the
# room a file has left to grow, and the check that an input is a regular file.
add_library(granclock_files src/atomic_file.cpp src/disk_space.cpp src/input_file.cpp)
target_include_directories(granclock_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_files PUBLIC granclock_system) # errors.hpp
granclock_warnings(granclock_files)
