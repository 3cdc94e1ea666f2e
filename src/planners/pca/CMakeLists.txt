uavca_add_planner(pca
  SOURCES pca_params.cpp miss_vector_resolution.cpp flyable_command.cpp pca_planner.cpp
  TESTS planners/pca/miss_vector_resolution_test.cpp planners/pca/pca_planner_test.cpp
        planners/pca/encounters_test.cpp)
