find_package(Eigen3 REQUIRED NO_MODULE)

add_library(granclock_analysis src/populations.cpp src/period.cpp src/hole_flux.cpp
                               src/batch_means.cpp src/gas_profiles.cpp)
target_include_directories(granclock_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(granclock_analysis PUBLIC granclock_engine PRIVATE Eigen3::Eigen)
granclock_warnings(granclock_analysis)
