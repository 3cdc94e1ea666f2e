uavca_add_planner(milp
  SOURCES milp_params.cpp cbc_solve.cpp horizon_model.cpp manoeuvres.cpp joint_plan.cpp
          milp_planner.cpp
  DEPS PkgConfig::CBC
  TESTS planners/milp/milp_planner_test.cpp)
if(UAVCA_MEMCHECK)
  target_compile_definitions(uavca_planner_milp PRIVATE UAVCA_WALL_CLOCK_STRETCH=60)
endif()
