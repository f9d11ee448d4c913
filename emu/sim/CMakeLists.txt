# c30_sim: a whole emulated C30 system (bus, CPU, peripherals, run loop).
add_library(c30_sim STATIC machine.cpp mailbox.cpp)
target_include_directories(c30_sim PUBLIC ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_sim PUBLIC c30_core c30_periph PRIVATE c30_warnings)
