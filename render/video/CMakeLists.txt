# Placeholder until the library lands.
add_library(granclock_video INTERFACE)
