# Libraries, lowest first: core <- io <- sph (the physics) <- the solver
# application; geometry (pre-processing) and signal (post-processing) are
# the utilities' libraries, not the solver's; parallel the decomposition over
# processors (decomposeParticles, reconstructParticles).
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(parallel)
add_subdirectory(sph)
add_subdirectory(geometry)
add_subdirectory(signal)
add_subdirectory(twoPhaseSph)
