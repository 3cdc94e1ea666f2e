add_executable(uavca_bench planning_bench.cpp run_bench.cpp milp_joint_bench.cpp scale_bench.cpp)
target_link_libraries(uavca_bench PRIVATE uavca::planners uavca::planner_milp uavca::sim uavca::study uavca::io benchmark::benchmark_main)
