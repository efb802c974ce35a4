add_library(granclock_engine src/simulator.cpp src/geometry.cpp src/polynomial.cpp src/placement.cpp
            src/state_check.cpp
                             src/drives/floor_factory.cpp src/drives/zero_amplitude.cpp
                             src/drives/saw_tooth.cpp src/drives/thermal.cpp
                             src/drives/sinusoidal.cpp src/drives/triangle.cpp
                             src/drives/piecewise_linear.cpp)
target_include_directories(granclock_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                            PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(granclock_engine PUBLIC granclock_system)
granclock_warnings(granclock_engine)
