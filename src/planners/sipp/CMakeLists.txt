uavca_add_planner(sipp
  SOURCES moving_obstacle.cpp safe_intervals.cpp obstacle_index.cpp kinematic_lattice.cpp
          sipp_search.cpp sipp_plan_path.cpp sipp_params.cpp sipp_planner.cpp
  TESTS planners/sipp/moving_obstacle_test.cpp planners/sipp/safe_intervals_test.cpp
        planners/sipp/kinematic_lattice_test.cpp planners/sipp/sipp_search_test.cpp
        planners/sipp/sipp_planner_test.cpp planners/sipp/obstacle_index_test.cpp)
