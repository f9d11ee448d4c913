# c30_hostlink: the host's link to the controller: the firmware on the emulated
# C30 through the mailbox (DspLink) or the same C compiled for the host (NativeLink).
add_library(c30_hostlink STATIC dsp_link.cpp native_link.cpp)
target_include_directories(c30_hostlink PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_hostlink PUBLIC c30_sim c30_arith c30_trace PRIVATE c30_controllers_native c30_warnings)
