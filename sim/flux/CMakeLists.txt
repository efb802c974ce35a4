# The paper's flux model: ODEs for the populations, their fixed points, attractors and
# scans (Boost.Odeint for time integration), plus its output files (HDF5, CSV).
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json REQUIRED)

# Boost 1.74's uBLAS (needed by the Rosenbrock stepper) does not compile as C++20.
add_library(granclock_flux_stiff OBJECT src/stiff.cpp)
set_target_properties(granclock_flux_stiff PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
target_include_directories(granclock_flux_stiff PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_flux_stiff PRIVATE granclock_system Boost::boost)
granclock_warnings(granclock_flux_stiff)

find_package(Eigen3 REQUIRED NO_MODULE)
add_library(granclock_flux src/model.cpp src/integrate.cpp src/attractor.cpp src/settings.cpp
                           src/files.cpp src/diagram.cpp
                           $<TARGET_OBJECTS:granclock_flux_stiff>)
target_include_directories(granclock_flux PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_flux PUBLIC granclock_system granclock_scene nlohmann_json::nlohmann_json
                                     granclock_drive
                                     PRIVATE Boost::boost Eigen3::Eigen granclock_hdf5
                                             granclock_files)
granclock_warnings(granclock_flux)
