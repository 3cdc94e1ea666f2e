uavca_add_planner(dijkstra
  SOURCES dijkstra_params.cpp
  DEPS uavca::planner_astar
  TESTS planners/dijkstra/dijkstra_planner_test.cpp
  TEST_DEPS uavca::planners)
