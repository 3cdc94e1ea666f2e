uavca_add_planner(cooperative
  SOURCES cooperative_params.cpp cooperative_planner.cpp
  DEPS uavca::planner_sipp
  TESTS planners/cooperative/cooperative_planner_test.cpp
        planners/cooperative/cooperative_simulation_test.cpp)
