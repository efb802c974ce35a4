add_library(granclock_engine src/simulator.cpp src/geometry.cpp src/polynomial.cpp src/placement.cpp)
target_include_directories(granclock_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(granclock_engine PUBLIC granclock_system granclock_scene)
granclock_warnings(granclock_engine)
