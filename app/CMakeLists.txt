add_executable(uavca main.cpp run_options.cpp cmd_generate.cpp cmd_simulate.cpp cmd_detect.cpp
               cmd_catalogue.cpp)
target_link_libraries(uavca PRIVATE uavca::io uavca::planners CLI11::CLI11)
