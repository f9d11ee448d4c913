# c30_coff: TI COFF object/executable files for the C3x: model, reader, writer,
# and the source-line information (line_info.hpp).
add_library(c30_coff STATIC coff_reader.cpp coff_writer.cpp line_info.cpp)
target_include_directories(c30_coff PUBLIC ${PROJECT_SOURCE_DIR}/emu)
target_link_libraries(c30_coff PRIVATE c30_diag c30_warnings)
