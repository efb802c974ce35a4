# The small RAII layer over the HDF5 C API that the run files and the flux model's
# files are written with. Link it PRIVATE: it is no part of their public headers.
find_package(HDF5 REQUIRED COMPONENTS C)
add_library(granclock_hdf5 src/hdf5_wrap.cpp)
target_include_directories(granclock_hdf5 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_hdf5 PUBLIC granclock_system HDF5::HDF5 # errors.hpp
                                     PRIVATE granclock_files)  # folder_of
granclock_warnings(granclock_hdf5)
