# c30_core: the emulated TMS320C30: bus and memory map, CPU and instruction handlers.
add_library(c30_core STATIC
  addressing.cpp
  batch_run.cpp
  bus.cpp
  cpu.cpp
  handlers/control.cpp
  handlers/data_moves.cpp
  handlers/exec_context.cpp
  handlers/handler_table.cpp
  handlers/parallel.cpp
  instruction_cache.cpp
  loader.cpp
  pipeline_model.cpp
  timing_memo.cpp
)
target_include_directories(c30_core PUBLIC ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_core PUBLIC c30_isa c30_arith c30_coff PRIVATE c30_warnings)
