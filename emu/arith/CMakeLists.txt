# c30_arith: the chip's float formats and ALU operations. Pure, allocation-free.
add_library(c30_arith STATIC
  formats.cpp
  float_ops.cpp
  int_ops.cpp
  number_text.cpp
)
target_include_directories(c30_arith PUBLIC ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_arith PRIVATE c30_warnings)
