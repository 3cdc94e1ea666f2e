function(uavca_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(uavca_${name} STATIC ${M_SOURCES})
  target_compile_options(uavca_${name} PRIVATE ${UAVCA_SANITIZE_OPTIMISATION})
  add_library(uavca::${name} ALIAS uavca_${name})
  target_include_directories(uavca_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(uavca_${name} PUBLIC ${M_DEPS})
endfunction()

uavca_module(core SOURCES core/rng.cpp core/angle.cpp core/params.cpp core/atomic_file.cpp core/limits.cpp)
uavca_module(world SOURCES world/field.cpp world/kinematics.cpp world/mission.cpp world/turning_points.cpp world/generator.cpp world/short_legs.cpp
             DEPS uavca::core)
uavca_module(detect SOURCES detect/cpa.cpp detect/conflict_detector.cpp detect/spatial_grid.cpp DEPS uavca::world)
uavca_module(plan SOURCES plan/planner.cpp plan/intent.cpp DEPS uavca::detect)
# A planner is one folder of src/planners/ with a CMakeLists.txt that calls uavca_add_planner:
# its module (uavca::planner_<name>, on top of uavca::plan), and its tests (paths under tests/,
# built into uavca_<name>_test by tests/CMakeLists.txt, linked with the module, uavca::sim and
# TEST_DEPS). docs/adding-a-planner.md is the whole recipe.
function(uavca_add_planner name)
  cmake_parse_arguments(P "" "" "SOURCES;DEPS;TESTS;TEST_DEPS" ${ARGN})
  uavca_module(planner_${name} SOURCES ${P_SOURCES} DEPS uavca::plan ${P_DEPS})
  set_property(GLOBAL APPEND PROPERTY UAVCA_PLANNER_MODULES ${name})
  set_property(GLOBAL PROPERTY UAVCA_PLANNER_TESTS_${name} ${P_TESTS})
  set_property(GLOBAL PROPERTY UAVCA_PLANNER_TEST_DEPS_${name} ${P_TEST_DEPS})
endfunction()
file(GLOB uavca_planner_folders LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/planners/*)
foreach(folder ${uavca_planner_folders})
  if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
get_property(uavca_planner_modules GLOBAL PROPERTY UAVCA_PLANNER_MODULES)
list(TRANSFORM uavca_planner_modules PREPEND uavca::planner_)
uavca_module(planners SOURCES planners/registry.cpp DEPS ${uavca_planner_modules})
uavca_module(sim SOURCES sim/guidance.cpp sim/autopilot.cpp sim/crash_check.cpp sim/crash_judge.cpp sim/metrics.cpp
             sim/metric_columns.cpp sim/metrics_recorder.cpp sim/avoidance_controller.cpp sim/world.cpp sim/simulator.cpp
             sim/sim_params.cpp sim/preset.cpp sim/score_sheet.cpp sim/testbed_geometry.cpp DEPS uavca::plan)
# MAVLink, written here from the published definitions: framing, messages, the mission protocol,
# UDP; and the link and simulated vehicles built on them.
uavca_module(link SOURCES link/frame.cpp link/messages.cpp link/udp.cpp link/mission_protocol.cpp link/mission_items.cpp
             link/avoidance_link.cpp link/simulated_fleet.cpp
             DEPS uavca::sim PkgConfig::GEOGRAPHICLIB)
uavca_module(check SOURCES check/trace_check.cpp DEPS uavca::core nlohmann_json::nlohmann_json)
uavca_module(study SOURCES study/study_spec.cpp study/study_presets.cpp study/study_settings.cpp study/study_plan.cpp
             study/study_runner.cpp study/flown_again.cpp study/time_left.cpp DEPS uavca::sim Threads::Threads nlohmann_json::nlohmann_json)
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
             io/results_store.cpp io/study_folder.cpp io/replay_pack.cpp io/replay_html.cpp io/course_file.cpp io/course_folder.cpp io/qgc_wpl.cpp io/kml.cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_template.cpp
             DEPS uavca::sim uavca::study nlohmann_json::nlohmann_json SQLite::SQLite3 ZLIB::ZLIB
             PkgConfig::GEOGRAPHICLIB)
