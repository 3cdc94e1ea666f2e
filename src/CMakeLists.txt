function(uavca_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(uavca_${name} STATIC ${M_SOURCES})
  target_compile_options(uavca_${name} PRIVATE ${UAVCA_SANITIZE_OPTIMISATION})
  add_library(uavca::${name} ALIAS uavca_${name})
  target_include_directories(uavca_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(uavca_${name} PUBLIC ${M_DEPS})
endfunction()

uavca_module(core SOURCES core/rng.cpp core/angle.cpp core/params.cpp core/atomic_file.cpp core/limits.cpp)
uavca_module(world SOURCES world/field.cpp world/kinematics.cpp world/mission.cpp world/turning_points.cpp world/generator.cpp
             DEPS uavca::core)
uavca_module(detect SOURCES detect/cpa.cpp detect/conflict_detector.cpp detect/spatial_grid.cpp DEPS uavca::world)
uavca_module(plan SOURCES plan/planner.cpp plan/intent.cpp plan/heading_path.cpp DEPS uavca::detect)
uavca_module(planner_none SOURCES planners/none/straight_planner.cpp DEPS uavca::plan)
uavca_module(planner_milp SOURCES planners/milp/milp_params.cpp planners/milp/cbc_solve.cpp planners/milp/horizon_model.cpp planners/milp/manoeuvres.cpp planners/milp/joint_plan.cpp planners/milp/milp_planner.cpp DEPS uavca::plan PkgConfig::CBC)
if(UAVCA_MEMCHECK)
  target_compile_definitions(uavca_planner_milp PRIVATE UAVCA_WALL_CLOCK_STRETCH=60)
endif()
uavca_module(planner_apf SOURCES planners/apf/forces.cpp planners/apf/elliptical_field.cpp planners/apf/steering.cpp planners/apf/apf_planner.cpp planners/apf/force_field_planner.cpp DEPS uavca::plan)
uavca_module(planner_dsas SOURCES planners/dsas/dsas_params.cpp planners/dsas/leg_separation.cpp planners/dsas/dsas_planner.cpp DEPS uavca::plan)
uavca_module(planner_mdp SOURCES planners/mdp/mdp_params.cpp planners/mdp/encounter_model.cpp planners/mdp/value_iteration.cpp planners/mdp/policy.cpp planners/mdp/policy_file.cpp planners/mdp/mdp_planner.cpp DEPS uavca::plan)
uavca_module(planner_orca SOURCES planners/orca/orca_params.cpp planners/orca/orca_half_plane.cpp planners/orca/linear_program.cpp planners/orca/neighbor_index.cpp planners/orca/fixed_wing.cpp planners/orca/orca_planner.cpp DEPS uavca::plan)
uavca_module(planner_pca SOURCES planners/pca/pca_params.cpp planners/pca/miss_vector_resolution.cpp planners/pca/flyable_command.cpp planners/pca/pca_planner.cpp DEPS uavca::plan)
uavca_module(planner_sipp SOURCES planners/sipp/moving_obstacle.cpp planners/sipp/safe_intervals.cpp planners/sipp/obstacle_index.cpp
             planners/sipp/kinematic_lattice.cpp planners/sipp/sipp_search.cpp
             planners/sipp/sipp_plan_path.cpp planners/sipp/sipp_planner.cpp DEPS uavca::plan)
uavca_module(planner_cooperative SOURCES planners/cooperative/cooperative_planner.cpp
             DEPS uavca::planner_sipp)
uavca_module(planner_astar SOURCES planners/astar/danger_grid.cpp planners/astar/heuristics.cpp planners/astar/right_of_way.cpp
             planners/astar/astar_planner.cpp planners/astar/adaptive_planner.cpp DEPS uavca::plan)
uavca_module(planners SOURCES planners/registry.cpp
             DEPS uavca::planner_none uavca::planner_astar uavca::planner_dsas
             uavca::planner_apf uavca::planner_milp uavca::planner_orca uavca::planner_pca uavca::planner_mdp uavca::planner_sipp
             uavca::planner_cooperative)
uavca_module(sim SOURCES sim/guidance.cpp sim/autopilot.cpp sim/crash_check.cpp sim/crash_judge.cpp sim/metrics.cpp
             sim/metrics_recorder.cpp sim/avoidance_controller.cpp sim/world.cpp sim/simulator.cpp
             sim/preset.cpp sim/score_sheet.cpp sim/testbed_geometry.cpp DEPS uavca::plan)
# MAVLink, written here from the published definitions: framing, messages, the mission protocol,
# UDP; and the link and simulated vehicles built on them.
uavca_module(link SOURCES link/frame.cpp link/messages.cpp link/udp.cpp link/mission_protocol.cpp link/mission_items.cpp
             link/avoidance_link.cpp link/simulated_fleet.cpp
             DEPS uavca::sim PkgConfig::GEOGRAPHICLIB)
uavca_module(check SOURCES check/trace_check.cpp DEPS uavca::core nlohmann_json::nlohmann_json)
uavca_module(study SOURCES study/study_spec.cpp study/study_runner.cpp DEPS uavca::sim Threads::Threads)
# The replay viewer's template is compiled in, so a replay needs nothing beside the binary.
# Reading it is not a dependency by itself: without this, an edited viewer would not be rebuilt.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/viewer/replay.html)
file(READ ${PROJECT_SOURCE_DIR}/viewer/replay.html UAVCA_VIEWER_HTML)
string(FIND "${UAVCA_VIEWER_HTML}" "/*UAVCA_TRACE*/" uavca_viewer_slot)
if(uavca_viewer_slot EQUAL -1)
  message(FATAL_ERROR "viewer/replay.html has no /*UAVCA_TRACE*/ slot")
endif()
# In pieces of at most 16,000 characters: ISO C++ asks compilers to take string literals of
# 65,536 characters only, and clang's -Wpedantic says so of a longer one.
string(LENGTH "${UAVCA_VIEWER_HTML}" uavca_viewer_length)
set(UAVCA_VIEWER_PIECES "")
foreach(offset RANGE 0 ${uavca_viewer_length} 16000)
  string(SUBSTRING "${UAVCA_VIEWER_HTML}" ${offset} 16000 uavca_viewer_piece)
  string(APPEND UAVCA_VIEWER_PIECES "      R\"uavca_viewer(${uavca_viewer_piece})uavca_viewer\",\n")
endforeach()
configure_file(io/viewer_template.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/viewer_template.cpp @ONLY)
uavca_module(io SOURCES io/scenario_json.cpp io/result_json.cpp io/trace_json.cpp
             io/results_store.cpp io/replay_pack.cpp io/replay_html.cpp io/course_file.cpp io/course_folder.cpp io/qgc_wpl.cpp io/kml.cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_template.cpp
             DEPS uavca::sim uavca::study nlohmann_json::nlohmann_json SQLite::SQLite3 ZLIB::ZLIB
             PkgConfig::GEOGRAPHICLIB)
