uavca_add_planner(mdp
  SOURCES mdp_params.cpp encounter_model.cpp value_iteration.cpp policy.cpp policy_file.cpp
          mdp_planner.cpp
  TESTS planners/mdp/encounter_model_test.cpp planners/mdp/value_iteration_test.cpp
        planners/mdp/policy_file_test.cpp planners/mdp/mdp_planner_test.cpp
        planners/mdp/encounters_test.cpp)
