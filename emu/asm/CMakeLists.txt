# c30_asm: the TMS320C30 assembler (TI/GNU C3x syntax -> COFF objects), in one
# file per stage: source reading, lexing, numbers, expressions, statements,
# operands, instruction encoding, the two-pass driver, the object writer and
# the listing. See docs/asm.md.
add_library(c30_asm STATIC
  canonical.cpp
  source_reader.cpp
  lexer.cpp
  numbers.cpp
  expression.cpp
  statement.cpp
  operand_parser.cpp
  symbols.cpp
  instruction_encoder.cpp
  directives.cpp
  assembler.cpp
  line_directives.cpp
  object_writer.cpp
  listing.cpp
  fuzz.cpp
)
target_include_directories(c30_asm PUBLIC ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_asm PUBLIC c30_isa c30_coff c30_diag c30_arith PRIVATE c30_warnings)
