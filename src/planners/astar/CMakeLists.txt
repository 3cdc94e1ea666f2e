uavca_add_planner(astar
  SOURCES danger_grid.cpp heuristics.cpp right_of_way.cpp astar_params.cpp astar_planner.cpp adaptive_params.cpp adaptive_planner.cpp
  TESTS planners/astar/heuristics_test.cpp planners/astar/right_of_way_test.cpp
        planners/astar/danger_grid_test.cpp planners/astar/astar_planner_test.cpp
        planners/astar/adaptive_planner_test.cpp
  TEST_DEPS uavca::planners)
