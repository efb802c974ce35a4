# One library per concern; each has a small public header under include/granclock/.
add_subdirectory(system)   # plain physical description shared by all (header only)
add_subdirectory(drive)    # the floor drives: their keys, checks and derived values
add_subdirectory(scene)    # TOML scenes -> System, with key checking and --set overrides
add_subdirectory(engine)   # the event-driven simulator
add_subdirectory(files)    # outputs written under a temporary name, renamed when complete
add_subdirectory(hdf5)     # the HDF5 layer of the run files and the flux model's files
add_subdirectory(runfile)  # HDF5 run files: parameters, counts, frames, checkpoints
add_subdirectory(flux)     # the paper's flux model (ODEs) beside the simulator
add_subdirectory(interrupt) # Ctrl-C as a request for a clean stop (runs and movies)
add_subdirectory(analysis)  # the state a count series shows (HOM, ASC, OSC, ...)
add_subdirectory(run)       # the one run loop: trajectories, samplers, runs into run files
add_subdirectory(export)    # frames for other tools: extended XYZ, H5MD, XDMF
add_subdirectory(sweep)     # sweeps: points, their runs, the results table
