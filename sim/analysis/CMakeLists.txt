find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)

add_library(granclock_analysis src/populations.cpp src/period.cpp src/hole_flux.cpp
                               src/batch_means.cpp src/gas_profiles.cpp src/population_json.cpp)
target_include_directories(granclock_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# nlohmann_json: population_json.hpp converts with it.
target_link_libraries(granclock_analysis PUBLIC granclock_system nlohmann_json::nlohmann_json
                                         PRIVATE Eigen3::Eigen)
granclock_warnings(granclock_analysis)
