# c30_trace_io: traces as candump CAN FD logs + JSON sidecar (write, strict read).
# c30_trace: capture from a sim::Machine, the SCARA field names, replay; and
# c30replay (tool/). docs/traces.md.
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)  # .log.gz traces
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of logs and firmware images
add_library(c30_trace_io STATIC trace.cpp sha256.cpp writer.cpp reader.cpp)
target_include_directories(c30_trace_io PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(c30_trace_io PRIVATE C30LAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(c30_trace_io PUBLIC nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB OpenSSL::Crypto c30_diag c30_warnings)
add_library(c30_trace STATIC capture.cpp replay.cpp scara_fields.cpp)
target_link_libraries(c30_trace PUBLIC c30_trace_io c30_sim c30_arith PRIVATE c30_warnings)
add_subdirectory(tool)
