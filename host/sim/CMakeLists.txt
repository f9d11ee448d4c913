# c30_hostsim: fixed-step integrators, the zero-order-hold plant stepper and
# the reference trajectories A-D. No DSP link here.
add_library(c30_hostsim STATIC stepper.cpp trajectory.cpp)
target_link_libraries(c30_hostsim PUBLIC c30_plant PRIVATE c30_warnings)
