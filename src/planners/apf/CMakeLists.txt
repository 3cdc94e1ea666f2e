uavca_add_planner(apf
  SOURCES forces.cpp elliptical_field.cpp steering.cpp apf_params.cpp apf_planner.cpp force_field_params.cpp force_field_planner.cpp
  TESTS planners/apf/forces_test.cpp planners/apf/apf_planner_test.cpp
        planners/apf/force_field_planner_test.cpp planners/apf/encounters_test.cpp)
