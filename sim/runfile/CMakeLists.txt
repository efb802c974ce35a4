# Placeholder until the library lands.
add_library(granclock_runfile INTERFACE)
target_include_directories(granclock_runfile INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
