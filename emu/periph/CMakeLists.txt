# c30_periph: the C30's on-chip peripherals as bus devices (timers, serial
# ports, DMA), each with catch-up synchronisation. See docs/peripherals.md.
add_library(c30_periph STATIC
  dma.cpp
  peripherals.cpp
  serial_port.cpp
  timer.cpp
)
target_include_directories(c30_periph PUBLIC ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_periph PUBLIC c30_core PRIVATE c30_warnings)
