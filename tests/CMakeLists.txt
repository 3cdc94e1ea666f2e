# One GoogleTest binary per module, in a tree that mirrors src/; the end-to-end tests drive the
# real `uavca` binary. Every test is registered with CTest through gtest_discover_tests.
include(GoogleTest)

# Under the sanitizers everything runs several times slower, and under valgrind some tens of
# times; a test's time limit grows with it.
if(UAVCA_MEMCHECK)
  set(uavca_slowdown 60)
  # Every test binary (and its discovery) runs under memcheck, and so do the children it
  # starts (through the shell), but for python, node, chromium and mpirun. Exit status 99 marks
  # an error; definite and indirect leaks are errors.
  find_program(UAVCA_VALGRIND valgrind REQUIRED)
  set(CMAKE_CROSSCOMPILING_EMULATOR
      ${UAVCA_VALGRIND} --tool=memcheck --error-exitcode=99 --leak-check=full
      --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
      --trace-children=yes --trace-children-skip=*python*,*node*,*chromium*,*npm*,*npx*,*mpirun*,*orterun*
      --num-callers=30 --quiet)
elseif(UAVCA_SANITIZE)
  set(uavca_slowdown 8)
else()
  set(uavca_slowdown 1)
endif()
math(EXPR uavca_test_timeout "120 * ${uavca_slowdown}")

function(uavca_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The mdp planner's policy cache goes into the build folder, never the user's.
  gtest_discover_tests(${name} NO_PRETTY_VALUES DISCOVERY_TIMEOUT 600
                       PROPERTIES TIMEOUT ${uavca_test_timeout}
                       ENVIRONMENT "UAVCA_CACHE_DIR=${CMAKE_BINARY_DIR}/cache")
endfunction()

uavca_test(uavca_core_test
  SOURCES core/angle_test.cpp core/rng_test.cpp core/params_test.cpp core/atomic_file_test.cpp core/limits_test.cpp
  DEPS uavca::core)

uavca_test(uavca_world_test
  SOURCES world/field_test.cpp world/kinematics_test.cpp world/mission_test.cpp
          world/generator_test.cpp world/turning_points_test.cpp world/short_legs_test.cpp
  DEPS uavca::world)

uavca_test(uavca_detect_test
  SOURCES detect/cpa_test.cpp detect/conflict_detector_test.cpp detect/spatial_grid_test.cpp
  DEPS uavca::detect)

uavca_test(uavca_planners_test SOURCES planners/registry_test.cpp DEPS uavca::planners)

# Each planner's own tests, as its folder's uavca_add_planner names them.
get_property(uavca_planner_modules GLOBAL PROPERTY UAVCA_PLANNER_MODULES)
foreach(planner ${uavca_planner_modules})
  get_property(planner_tests GLOBAL PROPERTY UAVCA_PLANNER_TESTS_${planner})
  get_property(planner_test_deps GLOBAL PROPERTY UAVCA_PLANNER_TEST_DEPS_${planner})
  if(planner_tests)
    uavca_test(uavca_${planner}_test SOURCES ${planner_tests}
               DEPS uavca::planner_${planner} uavca::sim ${planner_test_deps})
  endif()
endforeach()

uavca_test(uavca_sim_test
  SOURCES sim/crash_check_test.cpp sim/simulator_test.cpp sim/simulator_properties_test.cpp
          sim/preset_test.cpp sim/metrics_test.cpp sim/acceptance_test.cpp
          sim/comparison_acceptance_test.cpp sim/intent_acceptance_test.cpp
          sim/auburn_preset_test.cpp sim/tick_pairs_test.cpp
          sim/parallel_planning_test.cpp sim/autopilot_test.cpp sim/flown_plan_test.cpp
          sim/straight_intruders_test.cpp sim/rules_of_the_air_test.cpp sim/testbed_geometry_test.cpp
          sim/avoidance_controller_test.cpp sim/world_test.cpp sim/metric_columns_test.cpp
          sim/command_path_test.cpp
  DEPS uavca::sim uavca::planners uavca::study uavca::io)
target_compile_definitions(uavca_sim_test PRIVATE UAVCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The random-encounter properties fly fewer draws where everything runs slower.
target_compile_definitions(uavca_sim_test PRIVATE UAVCA_TEST_SLOWDOWN=${uavca_slowdown})

uavca_test(uavca_study_test SOURCES study/study_spec_test.cpp study/study_resume_test.cpp
          study/time_left_test.cpp
  DEPS uavca::study uavca::planners)

uavca_test(uavca_io_test
  SOURCES io/scenario_json_test.cpp io/result_json_test.cpp io/trace_json_test.cpp io/course_file_test.cpp io/qgc_wpl_test.cpp io/kml_test.cpp
          io/replay_pack_test.cpp io/results_store_test.cpp
  DEPS uavca::io uavca::planners ZLIB::ZLIB PkgConfig::GEOGRAPHICLIB SQLite::SQLite3)

uavca_test(uavca_e2e_test
  SOURCES e2e/cli_test.cpp e2e/encounters_test.cpp e2e/bad_input_test.cpp e2e/study_test.cpp
          e2e/replay_test.cpp e2e/link_test.cpp e2e/first_afternoon_test.cpp
          e2e/help_readme_test.cpp
  DEPS nlohmann_json::nlohmann_json ZLIB::ZLIB SQLite::SQLite3)
target_compile_definitions(uavca_e2e_test PRIVATE UAVCA_BINARY="$<TARGET_FILE:uavca>"
                                                  UAVCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(uavca_e2e_test uavca)
if(UAVCA_WITH_MPI)
  target_compile_definitions(uavca_e2e_test PRIVATE UAVCA_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# The report script on synthetic data: real PNG and SVG figures, a deterministic report.md, and
# exit status 2 on bad input (Debian's python with python3-matplotlib).
add_test(NAME report_selftest COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/report/testdata/selftest.py)
math(EXPR report_selftest_timeout "300 * ${uavca_slowdown}")
# COST: the longest tests start first, so that on a clean build folder (no timings yet) none
# of them is left running alone at the end.
set_tests_properties(report_selftest PROPERTIES TIMEOUT ${report_selftest_timeout} COST 60)
# The report package's pieces one by one (report/tests, plain unittest): reading by columns.json's
# types, the statistics, the thesis statements' rules, the trace's closest approach, the command line.
add_test(NAME report_unit
         COMMAND /usr/bin/python3 -m unittest discover -s ${PROJECT_SOURCE_DIR}/report/tests
                 -t ${PROJECT_SOURCE_DIR}/report)
math(EXPR report_unit_timeout "120 * ${uavca_slowdown}")
set_tests_properties(report_unit PROPERTIES TIMEOUT ${report_unit_timeout})
# The report on a small real study by the built binary, and report/testdata/columns.json (what the
# fake studies are written from) against the columns.json that study writes: a schema change
# fails here until the fixture follows it.
add_test(NAME report_real_study
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/report/testdata/real_study.py $<TARGET_FILE:uavca>)
math(EXPR report_real_study_timeout "120 * ${uavca_slowdown}")
set_tests_properties(report_real_study PROPERTIES TIMEOUT ${report_real_study_timeout})

# The replay viewer in a real browser (headless Chromium through playwright-core); the
# screenshots stay in the build folder as artifacts.
add_test(NAME browser_replay
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser_replay.sh $<TARGET_FILE:uavca>
                 ${CMAKE_BINARY_DIR}/artifacts/browser)
math(EXPR browser_replay_timeout "180 * ${uavca_slowdown}")
set_tests_properties(browser_replay PROPERTIES TIMEOUT ${browser_replay_timeout} COST 20)
add_test(NAME browser_replay_large
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser_replay.sh $<TARGET_FILE:uavca>
                 ${CMAKE_BINARY_DIR}/artifacts/browser large)
math(EXPR browser_replay_large_timeout "600 * ${uavca_slowdown}")
set_tests_properties(browser_replay_large PROPERTIES TIMEOUT ${browser_replay_large_timeout}
                     COST 15)

uavca_test(uavca_link_test
  SOURCES link/frame_test.cpp link/messages_test.cpp link/mission_protocol_test.cpp
  DEPS uavca::link)

# The MAVLink subset against node-mavlink, an independent implementation (npm, pinned in
# tests/mavlink): frames written here decoded there, and frames written there decoded here.
add_executable(mavlink_codec_tool link/mavlink_codec_tool.cpp)
target_link_libraries(mavlink_codec_tool PRIVATE uavca::link nlohmann_json::nlohmann_json)
add_test(NAME mavlink_cross_check
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/mavlink/cross_check.mjs
                 $<TARGET_FILE:mavlink_codec_tool>)
math(EXPR mavlink_cross_check_timeout "60 * ${uavca_slowdown}")
set_tests_properties(mavlink_cross_check PROPERTIES TIMEOUT ${mavlink_cross_check_timeout})

uavca_test(uavca_link_loop_test SOURCES link/loop_test.cpp DEPS uavca::link uavca::planners)

# The fuzz targets' seeds and past findings (fuzz/corpus, fuzz/regressions) replayed through the
# same target bodies the libFuzzer build runs (scripts/fuzz.sh).
uavca_test(uavca_fuzz_replay_test
  SOURCES fuzz/replay_corpus_test.cpp ${PROJECT_SOURCE_DIR}/fuzz/targets.cpp
  DEPS uavca::io uavca::link)
target_include_directories(uavca_fuzz_replay_test PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(uavca_fuzz_replay_test PRIVATE UAVCA_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")

# The independent checker of runs, against the simulator. The checker itself may link only
# uavca::core and the JSON library: it must share nothing with sim, detect or plan.
get_target_property(uavca_check_links uavca_check LINK_LIBRARIES)
if(NOT uavca_check_links STREQUAL "uavca::core;nlohmann_json::nlohmann_json")
  message(FATAL_ERROR "uavca_check links ${uavca_check_links}: only uavca::core and nlohmann_json")
endif()
uavca_test(uavca_check_test
  SOURCES check/trace_check_test.cpp
  DEPS uavca::check uavca::io uavca::planners)
target_compile_definitions(uavca_check_test PRIVATE UAVCA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
