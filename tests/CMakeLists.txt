find_package(Catch2 REQUIRED)
include(Catch)

add_library(granclock_catch_main STATIC catch_main.cpp)
target_link_libraries(granclock_catch_main PUBLIC Catch2::Catch2)

# The one temporary folder helper every test links (support/scratch_folder.hpp).
add_library(granclock_scratch_folder STATIC support/scratch_folder.cpp)
target_include_directories(granclock_scratch_folder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
granclock_warnings(granclock_scratch_folder)

# granclock_add_test(<name> SOURCES ... LIBS ... [LABELS ...] [PROPERTIES ...]): one Catch2
# executable, each TEST_CASE registered with ctest (with these further test properties).
# Label "unit" tests also run under the sanitizers. An entry whose name matches no test
# case fails (--warn NoTests) rather than passing with nothing run: ctest splits names at
# ';', so a name holding one would otherwise pass as two empty halves. Every test gets the
# scratch folder helper, so that no test needs a temporary folder of its own making.
function(granclock_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE granclock_catch_main granclock_scratch_folder ${T_LIBS})
  target_compile_definitions(${name} PRIVATE GRANCLOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  granclock_warnings(${name})
  catch_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} EXTRA_ARGS --warn NoTests
                       PROPERTIES LABELS "${T_LABELS}" ${T_PROPERTIES})
endfunction()

add_subdirectory(sim)
add_subdirectory(flux)
add_subdirectory(runfile)
add_subdirectory(run)
add_subdirectory(export)
add_subdirectory(sweep)
if(GRANCLOCK_WITH_RENDER)
  add_subdirectory(render)
  add_subdirectory(video)
  add_subdirectory(cli)
  # 1 398 bad inputs run through the whole program and classified (tests/corpus): none
  # may crash, hang or pass silently.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME bad_inputs_corpus
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/bad_inputs.py
                   $<TARGET_FILE:granclock> ${PROJECT_SOURCE_DIR}/scenes/ci-small.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus-scratch --jobs 2)
  set_tests_properties(bad_inputs_corpus PROPERTIES LABELS corpus TIMEOUT 1800)
endif()

# cmake --install into a scratch prefix, and the installed program run there
# (install/check_install.cmake); CITATION.cff's version against project(VERSION).
add_test(NAME install_and_run
         COMMAND ${CMAKE_COMMAND} -D BUILD_DIR=${PROJECT_BINARY_DIR}
                 -D VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.cmake)
set_tests_properties(install_and_run PROPERTIES LABELS install TIMEOUT 300)
add_test(NAME citation_version
         COMMAND ${CMAKE_COMMAND} -D CITATION=${PROJECT_SOURCE_DIR}/CITATION.cff
                 -D VERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/install/check_citation.cmake)
set_tests_properties(citation_version PROPERTIES LABELS install)

# The blocks of README.md and docs/*.md marked runnable, run with the built program
# (tests/docs/run_doc_blocks.py; the marker is in docs/architecture.md). They draw and
# film, so they need the renderer.
find_package(Python3 COMPONENTS Interpreter)
if(GRANCLOCK_WITH_RENDER AND Python3_Interpreter_FOUND)
  add_test(NAME docs_blocks
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_blocks.py
                   $<TARGET_FILE:granclock> ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_blocks PROPERTIES LABELS docs TIMEOUT 600)
endif()
