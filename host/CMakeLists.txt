# host/: the PC side of the lab (controls.md §1.1): the SCARA plant, its drives
# and sensors (plant/), integrators and trajectories (sim/), the link to the
# controller (link/), traces (trace/, docs/traces.md) and the experiments (lab/).
# See docs/experiments.md.
add_subdirectory(plant)
add_subdirectory(sim)
add_subdirectory(trace)
add_subdirectory(link)
add_subdirectory(lab)
