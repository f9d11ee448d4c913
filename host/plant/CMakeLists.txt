# c30_plant: the SCARA arm (model/data/free functions), its DC drives and its
# sensors. Plant models only: integrators live in host/sim, the DSP link elsewhere.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(c30_plant STATIC scara.cpp drive.cpp sensor.cpp plant.cpp)
target_include_directories(c30_plant PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(c30_plant PUBLIC Eigen3::Eigen PRIVATE c30_warnings)
add_subdirectory(tool)
