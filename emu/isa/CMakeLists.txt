# c30_isa: the one TMS320C30 instruction table and what reads it (decoder,
# encoder, disassembler). Allocation-free decode; see docs/isa.md.
add_library(c30_isa STATIC
  conditions.cpp
  decoder.cpp
  disassembler.cpp
  encoder.cpp
  foreign_encodings.cpp
  indirect_modes.cpp
  instruction_table.cpp
  mnemonics.cpp
  names.cpp
  operand_codec.cpp
  registers.cpp
  short_float_text.cpp
)
target_include_directories(c30_isa PUBLIC ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_isa PUBLIC c30_arith PRIVATE c30_warnings)
