uavca_add_planner(orca
  SOURCES orca_params.cpp orca_half_plane.cpp linear_program.cpp neighbor_index.cpp fixed_wing.cpp
          orca_planner.cpp
  TESTS planners/orca/orca_half_plane_test.cpp planners/orca/linear_program_test.cpp
        planners/orca/neighbor_index_test.cpp planners/orca/fixed_wing_test.cpp
        planners/orca/orca_planner_test.cpp planners/orca/encounters_test.cpp)
