# Error against run time of the flux model's integrators (explicit and stiff).
add_executable(bench_flux bench_flux.cpp)
target_link_libraries(bench_flux PRIVATE granclock_flux granclock_bench_timing)
granclock_warnings(bench_flux)
