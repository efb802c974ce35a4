# Placeholder until the library lands.
add_library(granclock_flux INTERFACE)
target_include_directories(granclock_flux INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
