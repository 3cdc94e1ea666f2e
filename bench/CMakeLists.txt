add_executable(uavca_bench planning_bench.cpp run_bench.cpp)
target_link_libraries(uavca_bench PRIVATE uavca::planners uavca::sim uavca::study uavca::io benchmark::benchmark_main)
