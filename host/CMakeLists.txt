# host/: the PC side of the lab (controls.md §1.1): the SCARA plant, its drives
# and sensors (plant/), integrators and trajectories (sim/). See docs/experiments.md.
add_subdirectory(plant)
add_subdirectory(sim)
add_subdirectory(trace)
