cmake_minimum_required(VERSION 3.20)
project(granclock VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Cluster nodes that only compute build without OSMesa, FFmpeg and Cairo.
option(GRANCLOCK_WITH_RENDER "Build the renderer, plots and movie encoder" ON)
option(GRANCLOCK_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(GRANCLOCK_TESTS "Build the tests" ON)
option(GRANCLOCK_BENCH "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GranclockWarnings)
# cmake --install: bin/granclock, share/doc/granclock (README, CITATION.cff, docs/) and
# share/granclock/scenes, where packagers and users look for them.
include(GNUInstallDirs)

# A trajectory must not depend on the target CPU: with -march=native (or any x86-64-v3)
# the compiler would fuse a * b + c into one FMA, rounded once instead of twice, and the
# run would drift from the same scene built without it. No contraction, in every target
# (docs/engine.md, "Determinism").
add_compile_options(-ffp-contract=off)

if(GRANCLOCK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(sim)
if(GRANCLOCK_WITH_RENDER)
  add_subdirectory(render)
endif()
add_subdirectory(sim/cli)
install(FILES README.md CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granclock/scenes
        FILES_MATCHING PATTERN "*.toml")

if(GRANCLOCK_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANCLOCK_BENCH)
  add_subdirectory(bench)
endif()
