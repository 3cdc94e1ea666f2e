// Properties of whole simulations over fixed lists of generated scenarios: kinematics
// invariants on every tick, missions always ending, determinism, and an independent check of
// the crash and conflict counts from the flown trace.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>

#include "sim/trace_checks.hpp"

namespace uavca {
namespace {

using testing_support::check_trace;
using testing_support::generated;
using testing_support::run;

// Every tick is the exact arc: no longer than speed * tick to 1e-9 (relative).
constexpr double kStepTolerance = 1e-9;

TEST(SimulateProperties, KinematicsInvariantsWithTheConservativePlanner) {
  const Preset preset;
  std::int64_t planner_calls = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    const Scenario s = generated(16, 500.0, seed);
    const RunOutput out = run(s, "astar-conservative", preset, true);
    check_trace(s, preset, out, kStepTolerance, true);
    // No UAV was held at the field's edge (which would have shortened its tick).
    EXPECT_EQ(out.metrics.boundary_clamps, 0);
    planner_calls += out.metrics.planner_calls;
  }
  EXPECT_GT(planner_calls, 100);  // avoidance was exercised
}

TEST(SimulateProperties, KinematicsInvariantsWithTheOtherPlanners) {
  const Preset preset;
  for (const char* planner : {"none", "astar-aggressive"}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      SCOPED_TRACE(testing::Message() << planner << " seed " << seed);
      const Scenario s = generated(16, 500.0, seed);
      check_trace(s, preset, run(s, planner, preset, true), kStepTolerance, true);
    }
  }
}

TEST(SimulateProperties, WithNoneEveryUavCompletesOrCrashes) {
  const Preset preset;
  for (const double field : {500.0, 1000.0}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const RunMetrics m = run(generated(16, field, seed), "none", preset).metrics;
      EXPECT_LT(m.duration_s, preset.sim.max_time_s) << "field " << field << " seed " << seed;
      for (const auto& u : m.uavs) {
        EXPECT_NE(u.completed, u.crashed) << "field " << field << " seed " << seed << " " << u.id;
        if (u.completed) {
          EXPECT_EQ(u.waypoints_reached, u.waypoints_total);
        }
      }
      EXPECT_EQ(m.missions_completed + m.crashed_uavs, 16);
    }
  }
}

TEST(SimulateProperties, WithTheAstarPlannersEveryMissionEnds) {
  // Avoidance may cost time but no UAV may orbit until max_time.
  const Preset preset;
  for (const char* planner : {"astar-conservative", "astar-aggressive"}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const RunMetrics m = run(generated(16, 500.0, seed), planner, preset).metrics;
      for (const auto& u : m.uavs) {
        EXPECT_TRUE(u.completed || u.crashed) << planner << " seed " << seed << " " << u.id;
      }
    }
  }
}

void expect_same_metrics(const RunMetrics& a, const RunMetrics& b) {
  // Every field except the plan_time_* timings.
  EXPECT_EQ(a.planner, b.planner);
  EXPECT_EQ(a.uav_count, b.uav_count);
  EXPECT_EQ(a.crashes, b.crashes);
  EXPECT_EQ(a.crashed_uavs, b.crashed_uavs);
  EXPECT_EQ(a.conflicts, b.conflicts);
  EXPECT_EQ(a.survival_rate, b.survival_rate);
  EXPECT_EQ(a.deviation_ratio_mean, b.deviation_ratio_mean);
  EXPECT_EQ(a.deviation_ratio_max, b.deviation_ratio_max);
  EXPECT_EQ(a.min_separation_m, b.min_separation_m);
  EXPECT_EQ(a.missions_completed, b.missions_completed);
  EXPECT_EQ(a.time_to_complete_s_mean, b.time_to_complete_s_mean);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.planner_calls, b.planner_calls);
  EXPECT_EQ(a.nodes_expanded, b.nodes_expanded);
  EXPECT_EQ(a.fallbacks, b.fallbacks);
  EXPECT_EQ(a.boundary_clamps, b.boundary_clamps);
  ASSERT_EQ(a.crash_events.size(), b.crash_events.size());
  for (std::size_t i = 0; i < a.crash_events.size(); ++i) {
    EXPECT_EQ(a.crash_events[i].time_s, b.crash_events[i].time_s);
    EXPECT_EQ(a.crash_events[i].uav_a, b.crash_events[i].uav_a);
    EXPECT_EQ(a.crash_events[i].uav_b, b.crash_events[i].uav_b);
    EXPECT_EQ(a.crash_events[i].position_m, b.crash_events[i].position_m);
    EXPECT_EQ(a.crash_events[i].distance_m, b.crash_events[i].distance_m);
  }
  ASSERT_EQ(a.uavs.size(), b.uavs.size());
  for (std::size_t i = 0; i < a.uavs.size(); ++i) {
    const UavOutcome &x = a.uavs[i], &y = b.uavs[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.crashed, y.crashed);
    EXPECT_EQ(x.crash_time_s, y.crash_time_s);
    EXPECT_EQ(x.waypoints_reached, y.waypoints_reached);
    EXPECT_EQ(x.completed, y.completed);
    EXPECT_EQ(x.completion_time_s, y.completion_time_s);
    EXPECT_EQ(x.distance_flown_m, y.distance_flown_m);
    EXPECT_EQ(x.deviation_ratio, y.deviation_ratio);
    EXPECT_EQ(x.planner_calls, y.planner_calls);
    EXPECT_EQ(x.fallbacks, y.fallbacks);
  }
}

TEST(SimulateProperties, SameScenarioTwiceGivesIdenticalMetricsForEveryPlanner) {
  const Preset preset;
  for (const auto& entry : planner_registry()) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
      SCOPED_TRACE(testing::Message() << entry.name << " seed " << seed);
      const Scenario s = generated(16, 500.0, seed);
      const RunOutput a = run(s, entry.name, preset, true);
      const RunOutput b = run(s, entry.name, preset, true);
      expect_same_metrics(a.metrics, b.metrics);
      ASSERT_EQ(a.trace->plans.size(), b.trace->plans.size());
      for (std::size_t i = 0; i < a.trace->plans.size(); ++i) {
        EXPECT_EQ(a.trace->plans[i].path_m, b.trace->plans[i].path_m);
      }
      for (std::size_t i = 0; i < s.uavs.size(); ++i) {
        ASSERT_EQ(a.trace->samples[i].size(), b.trace->samples[i].size());
        EXPECT_EQ(a.trace->samples[i].back().position_m, b.trace->samples[i].back().position_m);
      }
    }
  }
}

TEST(SimulateProperties, TheNUavRunSharesItsUavsWithTheLargest) {
  // Nesting reaches the simulator: the 4-UAV run flies the 16-UAV run's first four UAVs. With
  // no avoidance each flies its mission whatever the others do, so a UAV that completes its
  // mission in both runs flies the same distance in the same time in both.
  const Scenario big = generated(16, 500.0, 4);
  const Scenario small = generated(4, 500.0, 4);
  const RunMetrics m_big = run(big, "none").metrics;
  const RunMetrics m_small = run(small, "none").metrics;
  ASSERT_EQ(m_small.uavs.size(), 4u);
  int compared = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const UavOutcome& a = m_small.uavs[i];
    const UavOutcome& b = m_big.uavs[i];
    EXPECT_EQ(a.straight_length_m, b.straight_length_m) << i;
    if (!a.completed || !b.completed) continue;
    ++compared;
    EXPECT_EQ(a.distance_flown_m, b.distance_flown_m) << i;
    EXPECT_EQ(a.completion_time_s, b.completion_time_s) << i;
    EXPECT_EQ(a.waypoint_passes.size(), b.waypoint_passes.size()) << i;
  }
  EXPECT_GE(compared, 2);
}

}  // namespace
}  // namespace uavca
