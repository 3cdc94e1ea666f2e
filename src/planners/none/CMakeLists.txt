uavca_add_planner(none
  SOURCES straight_planner.cpp)
