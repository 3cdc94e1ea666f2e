uavca_add_planner(dsas
  SOURCES dsas_params.cpp leg_separation.cpp dsas_planner.cpp
  TESTS planners/dsas/dsas_planner_test.cpp)
