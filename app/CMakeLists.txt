# The commands as a library, so that the Python module (python/) runs the same code as the
# command line: the same options resolved, the same planners configured, the same study.
add_library(uavca_cli STATIC run_options.cpp option_checks.cpp cmd_generate.cpp cmd_simulate.cpp
            cmd_detect.cpp cmd_catalogue.cpp cmd_study.cpp study_ranks.cpp cmd_replay.cpp
            external_script.cpp cmd_mdp_solve.cpp cmd_export.cpp cmd_link.cpp cmd_check.cpp)
target_compile_options(uavca_cli PRIVATE ${UAVCA_SANITIZE_OPTIMISATION})
target_include_directories(uavca_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# `uavca report` and `uavca plot-run` run the figure scripts of the source tree (or
# $UAVCA_REPORT_SCRIPT, $UAVCA_PLOT_RUN_SCRIPT).
target_compile_definitions(uavca_cli PRIVATE
  UAVCA_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/report/make_report.py"
  UAVCA_PLOT_RUN_SCRIPT="${PROJECT_SOURCE_DIR}/report/plot_run.py")
target_link_libraries(uavca_cli PUBLIC uavca::io uavca::link uavca::study uavca::planners
                      uavca::planner_mdp uavca::check CLI11::CLI11)

add_executable(uavca main.cpp)
target_compile_options(uavca PRIVATE ${UAVCA_SANITIZE_OPTIMISATION})
target_link_libraries(uavca PRIVATE uavca_cli)

# `mpirun -np K uavca study ...` spreads a study over K processes (Open MPI from Debian).
option(UAVCA_WITH_MPI "Build uavca study with MPI" OFF)
if(UAVCA_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_compile_definitions(uavca_cli PRIVATE UAVCA_WITH_MPI)
  target_link_libraries(uavca_cli PUBLIC MPI::MPI_CXX)
endif()
