add_executable(uavca main.cpp run_options.cpp option_checks.cpp cmd_generate.cpp cmd_simulate.cpp cmd_detect.cpp
               cmd_catalogue.cpp cmd_study.cpp study_ranks.cpp cmd_replay.cpp external_script.cpp
               cmd_mdp_solve.cpp cmd_export.cpp cmd_link.cpp cmd_check.cpp)
target_compile_options(uavca PRIVATE ${UAVCA_SANITIZE_OPTIMISATION})
# `uavca report` and `uavca plot-run` run the figure scripts of the source tree (or
# $UAVCA_REPORT_SCRIPT, $UAVCA_PLOT_RUN_SCRIPT).
target_compile_definitions(uavca PRIVATE
  UAVCA_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/report/make_report.py"
  UAVCA_PLOT_RUN_SCRIPT="${PROJECT_SOURCE_DIR}/report/plot_run.py")
target_link_libraries(uavca PRIVATE uavca::io uavca::link uavca::study uavca::planners uavca::planner_mdp uavca::check
                      CLI11::CLI11)

# `mpirun -np K uavca study ...` spreads a study over K processes (Open MPI from Debian).
option(UAVCA_WITH_MPI "Build uavca study with MPI" OFF)
if(UAVCA_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_compile_definitions(uavca PRIVATE UAVCA_WITH_MPI)
  target_link_libraries(uavca PRIVATE MPI::MPI_CXX)
endif()
