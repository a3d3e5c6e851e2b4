# One target per module; each depends only on modules above it in this list.
add_subdirectory(common)   # Vec3, typed errors, parameter schema and values
add_subdirectory(grains)   # grain storage, materials, generation
add_subdirectory(mesh)     # the structured grid and the fluid fields the coupling exchanges
add_subdirectory(sim)      # System state, Effect contract, integrator, time loop
add_subdirectory(dem)      # contacts, walls, gravity, neighbour search
add_subdirectory(fluid)    # volume-averaged Navier-Stokes, SUNDIALS integrator adapter
add_subdirectory(coupling) # void fraction, fluid forces on grains, exchange
add_subdirectory(probes)   # time-series probes a scene chooses: wall forces, flow rates, ...
add_subdirectory(effects)  # the registry: one line per effect
add_subdirectory(io)       # HDF5 snapshots, time series, XDMF, checkpoints
add_subdirectory(analysis) # GCI; the bed analysis of a run's snapshots (bedshear analyze)
add_subdirectory(scene)    # scene files: schema, reader, validation, building a Simulation
add_subdirectory(interop)  # LIGGGHTS: decks of DEM-only scenes, its dumps into run folders
