# c30_lab: experiments: configs, controller parameters, the closed loop,
# summaries and cycle budgets. The plant is host/plant + host/sim; the link to
# the controller is host/link.
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
add_library(c30_lab STATIC config.cpp gains.cpp experiment.cpp summary.cpp budget.cpp runner.cpp)
target_link_libraries(c30_lab PUBLIC c30_hostlink c30_hostsim c30_profile nlohmann_json::nlohmann_json
                      PRIVATE tomlplusplus::tomlplusplus c30_warnings)
target_compile_definitions(c30_lab PRIVATE
  C30LAB_FIRMWARE="${C30LAB_FIRMWARE_IMAGE}"
  C30LAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(NOT C30_PYTHON)  # the Python module takes the firmware path at run time
  add_dependencies(c30_lab scara_firmware)
endif()
add_subdirectory(tool)
add_subdirectory(bench)
