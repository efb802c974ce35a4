# The one thin command-line program on top of the libraries.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
set(cli_sources main.cpp cmd_run.cpp cmd_model.cpp cmd_analyze.cpp cmd_export.cpp cmd_flux.cpp
                cmd_assumptions.cpp flux_report.cpp cmd_sweep.cpp cmd_keys.cpp)
if(GRANCLOCK_WITH_RENDER)
  list(APPEND cli_sources cmd_render.cpp cmd_plot.cpp run_media.cpp movie_plan.cpp)
else()
  list(APPEND cli_sources run_media_none.cpp)
endif()
add_executable(granclock ${cli_sources})
# The binary sits at build/granclock, where the README's first command runs it.
set_target_properties(granclock PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(granclock PRIVATE granclock_run granclock_engine granclock_scene
                                        granclock_runfile granclock_files granclock_export
                                        granclock_flux granclock_interrupt granclock_analysis
                                        granclock_sweep nlohmann_json::nlohmann_json
                                        CLI11::CLI11)
if(GRANCLOCK_WITH_RENDER)
  target_compile_definitions(granclock PRIVATE GRANCLOCK_WITH_RENDER=1)
  target_link_libraries(granclock PRIVATE granclock_capture granclock_render granclock_video
                                          granclock_plot granclock_figures)
endif()
target_compile_definitions(granclock PRIVATE GRANCLOCK_VERSION="${PROJECT_VERSION}")
granclock_warnings(granclock)
install(TARGETS granclock RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
