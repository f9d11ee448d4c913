# c30_trace: capture and read traces (candump CAN FD logs + JSON sidecar), the
# replay engine, and c30replay (tool/). docs/traces.md.
find_package(nlohmann_json 3 REQUIRED)
add_library(c30_trace STATIC trace.cpp sha256.cpp writer.cpp reader.cpp capture.cpp replay.cpp scara_fields.cpp)
target_include_directories(c30_trace PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(c30_trace PRIVATE C30LAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(c30_trace PUBLIC c30_sim c30_arith PRIVATE nlohmann_json::nlohmann_json c30_warnings)
add_subdirectory(tool)
