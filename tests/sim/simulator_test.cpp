// The simulation loop on hand-built encounters whose outcome can be worked out by hand.
#include "sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/test_support.hpp"

namespace uavca {
namespace {

using testing_support::run;
using testing_support::scenario;
using testing_support::uav;

// Least distance between two UAVs over the samples they were both airborne at.
double min_sample_distance(const Trace& t, std::size_t a, std::size_t b) {
  double d = std::numeric_limits<double>::infinity();
  const auto& sa = t.samples[a];
  const auto& sb = t.samples[b];
  for (std::size_t k = 0; k < std::min(sa.size(), sb.size()); ++k) {
    d = std::min(d, distance(sa[k].position_m, sb[k].position_m));
  }
  return d;
}

TEST(Simulate, CrashBetweenSamplesIsACrash) {
  // 50 m/s each, 0.1 s ticks: 10 m closer per tick. 305 m apart, so after 30 ticks they are
  // 5 m apart and after 31 ticks 5 m apart the other way: no sample is within 4.11 m, but
  // they passed through each other.
  // A 2 km field, the pair in its middle: the field guard (one 130 m turn radius at 50 m/s)
  // stays out of it.
  const Scenario s = scenario(
      {uav("a", {900, 1000}, {{1400, 1000}}, 50.0), uav("b", {1205, 1000}, {{600, 1000}}, 50.0)},
      2000.0);
  const RunOutput out = run(s, "none", Preset{}, true);
  ASSERT_TRUE(out.trace.has_value());
  EXPECT_GT(min_sample_distance(*out.trace, 0, 1), 4.11);
  EXPECT_EQ(out.metrics.crashes, 1);
  EXPECT_EQ(out.metrics.crashed_uavs, 2);
  EXPECT_EQ(out.metrics.survival_rate, 0.0);
  EXPECT_NEAR(out.metrics.min_separation_m, 0.0, 1e-6);
  ASSERT_EQ(out.metrics.crash_events.size(), 1u);
  const CrashEvent& c = out.metrics.crash_events[0];
  EXPECT_EQ(c.uav_a, "a");
  EXPECT_EQ(c.uav_b, "b");
  EXPECT_NEAR(c.time_s, 3.1, 1e-9);  // the end of the tick in which they met
  EXPECT_NEAR(c.distance_m, 0.0, 1e-6);
  EXPECT_NEAR(c.position_m.x, 1052.5, 1e-6);
}

TEST(Simulate, SampleOnlyCheckWouldMissIt) {
  // 305.5 m apart: 5.5 m, then 4.5 m the other way at the samples; still a crash. A pair
  // that really misses by more than the crash distance is not.
  const Scenario through = scenario(
      {uav("a", {900, 1000}, {{1400, 1000}}, 50.0), uav("b", {1205.5, 1000}, {{600, 1000}}, 50.0)},
      2000.0);
  const RunOutput out = run(through, "none", Preset{}, true);
  EXPECT_GT(min_sample_distance(*out.trace, 0, 1), 4.11);
  EXPECT_EQ(out.metrics.crashes, 1);
  const Scenario offset = scenario({uav("a", {900, 1000}, {{1400, 1000}}, 50.0),
                                    uav("b", {1205, 1004.5}, {{600, 1004.5}}, 50.0)},
                                   2000.0);
  const RunOutput miss = run(offset, "none");
  EXPECT_EQ(miss.metrics.crashes, 0);
  EXPECT_NEAR(miss.metrics.min_separation_m, 4.5, 1e-6);
}

TEST(Simulate, TwentyMetreMissCountsConflictsAndNoCrash) {
  // Head-on on lines 20 m apart at 5 m/s: within 30 m while |dx| < sqrt(30^2 - 20^2) = 22.4 m,
  // dx = 300 - 10 t: t in (27.8, 32.2), the decision steps t = 28 ... 32.
  const Scenario s =
      scenario({uav("a", {100, 250}, {{400, 250}}), uav("b", {400, 270}, {{100, 270}})});
  const RunOutput out = run(s, "none");
  EXPECT_EQ(out.metrics.crashes, 0);
  EXPECT_EQ(out.metrics.crashed_uavs, 0);
  EXPECT_EQ(out.metrics.conflicts, 5);
  EXPECT_NEAR(out.metrics.min_separation_m, 20.0, 1e-6);
  EXPECT_EQ(out.metrics.missions_completed, 2);
  EXPECT_EQ(out.metrics.survival_rate, 1.0);
}

TEST(Simulate, CrashedUavsAreRemovedAndTheRunGoesOn) {
  // a and b meet head-on at (250, 250) at t = 30; c flies far to the south and finishes.
  const Scenario s =
      scenario({uav("a", {100, 250}, {{400, 250}}), uav("b", {400, 250}, {{100, 250}}),
                uav("c", {100, 100}, {{400, 100}})});
  const RunOutput out = run(s, "none", Preset{}, true);
  const RunMetrics& m = out.metrics;
  EXPECT_EQ(m.crashes, 1);  // removed at once: no second event while they overlap
  EXPECT_EQ(m.crashed_uavs, 2);
  EXPECT_EQ(m.missions_completed, 1);
  EXPECT_NEAR(m.survival_rate, 1.0 / 3.0, 1e-12);
  ASSERT_EQ(m.uavs.size(), 3u);
  EXPECT_TRUE(m.uavs[0].crashed);
  EXPECT_TRUE(m.uavs[1].crashed);
  EXPECT_FALSE(m.uavs[0].completed);
  EXPECT_FALSE(m.uavs[2].crashed);
  EXPECT_TRUE(m.uavs[2].completed);
  EXPECT_EQ(m.uavs[2].waypoints_reached, 1);
  // Closer than 4.11 m from t = (300 - 4.11) / 10 = 29.59 s: the tick ending at 29.6 s.
  ASSERT_TRUE(m.uavs[0].crash_time_s.has_value());
  EXPECT_NEAR(*m.uavs[0].crash_time_s, 29.6, 1e-6);
  // c reaches the 10 m acceptance radius after 290 m: 58 s.
  ASSERT_TRUE(m.uavs[2].completion_time_s.has_value());
  EXPECT_NEAR(*m.uavs[2].completion_time_s, 58.0, 0.1);
  EXPECT_GE(m.duration_s, 58.0 - 0.1);
  // A crashed UAV leaves the airspace: its trace ends with one "crashed" sample.
  const auto& sa = out.trace->samples[0];
  ASSERT_FALSE(sa.empty());
  EXPECT_EQ(sa.back().phase, UavPhase::kCrashed);
  EXPECT_NEAR(sa.back().time_s, 29.6, 1e-6);
  EXPECT_EQ(out.trace->samples[2].back().phase, UavPhase::kDone);
}

TEST(Simulate, SurvivalRateIsUncrashedOverAll) {
  // Two crashing pairs and one survivor: (5 - 4) / 5.
  const Scenario s =
      scenario({uav("a", {100, 250}, {{400, 250}}), uav("b", {400, 250}, {{100, 250}}),
                uav("c", {100, 100}, {{400, 100}}), uav("d", {100, 400}, {{400, 400}}),
                uav("e", {400, 400}, {{100, 400}})});
  const RunMetrics m = run(s, "none").metrics;
  EXPECT_EQ(m.crashes, 2);
  EXPECT_EQ(m.crashed_uavs, 4);
  EXPECT_NEAR(m.survival_rate, 0.2, 1e-12);
  EXPECT_EQ(m.uav_count, 5);
}

TEST(Simulate, StraightMissionHasDeviationRatioNearOne) {
  const Scenario s = scenario({uav("a", {100, 250}, {{400, 250}})});
  const RunMetrics m = run(s, "none").metrics;
  ASSERT_TRUE(m.deviation_ratio_mean.has_value());
  EXPECT_NEAR(*m.deviation_ratio_mean, 1.0, 0.05);
  EXPECT_LE(*m.deviation_ratio_mean, 1.0 + 1e-9);
  ASSERT_TRUE(m.uavs[0].deviation_ratio.has_value());
  EXPECT_NEAR(m.uavs[0].straight_length_m, 300.0, 1e-9);
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.conflicts, 0);
  EXPECT_TRUE(std::isinf(m.min_separation_m));  // nobody to be separated from
  EXPECT_EQ(m.planner_calls, 0);                // no threat, no planning
}

TEST(Simulate, TurningMissionDeviatesMoreThanStraight) {
  // A 90 degree corner: the turn circle cuts the corner, the pursuit is still close to 1.
  const Scenario s = scenario({uav("a", {100, 100}, {{300, 100}, {300, 300}})});
  const RunMetrics m = run(s, "none").metrics;
  ASSERT_TRUE(m.deviation_ratio_mean.has_value());
  EXPECT_NEAR(*m.deviation_ratio_mean, 1.0, 0.1);
  EXPECT_EQ(m.missions_completed, 1);
}

TEST(Simulate, CellRuleCountsASameCellCrash) {
  // a flies east at 5 m/s along y = 250.2; b catches up at 6 m/s along y = 254.8 (4.6 m apart,
  // more than the 4.11 m crash distance). At t = 6 both are at x = 130.5: cell (26, 50).
  const Scenario s = scenario({uav("a", {100.5, 250.2}, {{450, 250.2}}, 5.0),
                               uav("b", {94.5, 254.8}, {{450, 254.8}}, 6.0)});
  const RunMetrics by_distance = run(s, "none").metrics;
  EXPECT_EQ(by_distance.crashes, 0);
  EXPECT_EQ(by_distance.crash_rule, CrashRule::kDistance);
  EXPECT_NEAR(by_distance.min_separation_m, 4.6, 1e-6);

  Preset cell;
  ASSERT_TRUE(cell.apply({"crash_rule", "cell"}));
  const RunMetrics by_cell = run(s, "none", cell).metrics;
  EXPECT_EQ(by_cell.crash_rule, CrashRule::kCell);
  EXPECT_EQ(by_cell.crashes, 1);
  EXPECT_EQ(by_cell.crashed_uavs, 2);
  ASSERT_EQ(by_cell.crash_events.size(), 1u);
  EXPECT_NEAR(by_cell.crash_events[0].time_s, 6.0, 1e-6);
}

TEST(Simulate, CellRuleCountsASwapOfCells) {
  // Head-on 4.6 m apart sideways in the same row: at step 10 a is in cell 30 and b in 31,
  // at step 11 they have swapped.
  const Scenario s =
      scenario({uav("a", {102.5, 250.2}, {{450, 250.2}}), uav("b", {207.5, 254.8}, {{50, 254.8}})});
  EXPECT_EQ(run(s, "none").metrics.crashes, 0);
  Preset cell;
  ASSERT_TRUE(cell.apply({"crash_rule", "cell"}));
  const RunMetrics m = run(s, "none", cell).metrics;
  EXPECT_EQ(m.crashes, 1);
  ASSERT_EQ(m.crash_events.size(), 1u);
  EXPECT_NEAR(m.crash_events[0].time_s, 11.0, 1e-6);
}

TEST(Simulate, CellRuleIgnoresCloseUavsInDifferentCells) {
  // 3 m apart, parallel, in rows 49 and 50: a crash by distance, none by the cell rule.
  const Scenario s =
      scenario({uav("a", {100, 249}, {{400, 249}}), uav("b", {100, 252}, {{400, 252}})});
  EXPECT_EQ(run(s, "none").metrics.crashes, 1);
  Preset cell;
  ASSERT_TRUE(cell.apply({"crash_rule", "cell"}));
  EXPECT_EQ(run(s, "none", cell).metrics.crashes, 0);
}

TEST(Simulate, CrashDistanceParameterIsHonoured) {
  const Scenario s =
      scenario({uav("a", {100, 250}, {{400, 250}}), uav("b", {400, 270}, {{100, 270}})});
  Preset wide;
  ASSERT_TRUE(wide.apply({"crash_distance_m", "25"}));
  EXPECT_EQ(run(s, "none", wide).metrics.crashes, 1);
}

TEST(Simulate, HeadOnAndCrossingAreResolvedByTheConservativePlanner) {
  const Scenario head_on =
      scenario({uav("a", {100, 250}, {{400, 250}}), uav("b", {400, 250}, {{100, 250}})});
  const Scenario crossing =
      scenario({uav("a", {100, 250}, {{400, 250}}), uav("b", {250, 100}, {{250, 400}})});
  for (const Scenario* s : {&head_on, &crossing}) {
    EXPECT_GE(run(*s, "none").metrics.crashes, 1);
    const RunMetrics m = run(*s, "astar-conservative").metrics;
    EXPECT_EQ(m.crashes, 0);
    EXPECT_EQ(m.missions_completed, 2);
    EXPECT_GT(m.planner_calls, 0);
    EXPECT_GT(m.nodes_expanded, 0);
    EXPECT_GE(m.plan_time_ms_p99, m.plan_time_ms_p50);
  }
}

TEST(Simulate, HeadOnIsResolvedByTheAggressivePlanner) {
  const Scenario head_on =
      scenario({uav("a", {100, 250}, {{400, 250}}), uav("b", {400, 250}, {{100, 250}})});
  const RunMetrics m = run(head_on, "astar-aggressive").metrics;
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, 2);
}

TEST(Simulate, CrossingIsResolvedByTheAggressivePlanner) {
  const Scenario crossing =
      scenario({uav("a", {100, 250}, {{400, 250}}), uav("b", {250, 100}, {{250, 400}})});
  const RunMetrics m = run(crossing, "astar-aggressive").metrics;
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.missions_completed, 2);
}

TEST(Simulate, MaxTimeStopsTheRun) {
  const Scenario s = scenario({uav("a", {100, 250}, {{400, 250}})});
  Preset short_run;
  ASSERT_TRUE(short_run.apply({"max_time_s", "10"}));
  const RunMetrics m = run(s, "none", short_run).metrics;
  EXPECT_NEAR(m.duration_s, 10.0, 1e-9);
  EXPECT_EQ(m.missions_completed, 0);
  EXPECT_FALSE(m.uavs[0].completed);
  EXPECT_FALSE(m.deviation_ratio_mean.has_value());  // no finished mission to compare
  EXPECT_NEAR(m.uavs[0].distance_flown_m, 50.0, 1e-6);
}

TEST(Simulate, AllWaypointsReachedInOrder) {
  const Scenario s =
      scenario({uav("a", {100, 100}, {{150, 100}, {150, 150}, {100, 150}, {100, 100}})});
  const RunMetrics m = run(s, "none").metrics;
  EXPECT_EQ(m.uavs[0].waypoints_reached, 4);
  EXPECT_EQ(m.uavs[0].waypoints_total, 4);
  EXPECT_TRUE(m.uavs[0].completed);
}

}  // namespace
}  // namespace uavca
