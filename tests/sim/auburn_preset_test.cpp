// The `auburn` preset: the AU_UAV_ROS test bed's simulator and evaluator rules, on head-on
// passes whose collision time, conflicts and score follow from the rules by hand. Its planes
// move in latitude and longitude and its distances are haversines on a 6,371,000 m sphere
// (sim/testbed_geometry.hpp): along a meridian a local metre of the course geodesy (111,200 m a
// degree) is kNorthSouth of a haversine metre.
#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "sim/score_sheet.hpp"
#include "sim/test_support.hpp"
#include "sim/testbed_geometry.hpp"

namespace uavca {
namespace {

using testing_support::run;
using testing_support::scenario;
using testing_support::uav;

// 6,371,000 x pi / 180 / 111,200: the sphere's metres in a course-geodesy metre north or south.
const double kNorthSouth = 6371000.0 * kPi / 180.0 / 111200.0;

// A flies north from (500, 100) to (500, 900), starting north (the preset's start heading);
// B flies south from (500 + offset, 600), its heading given, to (500 + offset, 100). They close
// at 2 x 11.176 m/s from 500 m: at update k they are 500 - 22.352 k apart along the line.
Scenario head_on(double offset_m, const Preset& preset) {
  UavMission a = uav("a", {500, 100}, {{500, 900}}, preset.world.speed_mps);
  UavMission b = uav("b", {500 + offset_m, 600}, {{500 + offset_m, 100}}, preset.world.speed_mps);
  a.spec.max_turn_rate_rad_s = b.spec.max_turn_rate_rad_s =
      deg_to_rad(preset.world.max_turn_rate_dps);
  b.heading_rad = kPi;
  return scenario({a, b}, 1000.0);
}

TEST(AuburnPreset, HeadOnCollidesAtTheFirstUpdateCloserThan12m) {
  const Preset preset = preset_by_name("auburn");
  const RunMetrics m = run(head_on(0.0, preset), "none", preset).metrics;
  // 500 - 22.352 k: 30.6 m at update 21 (no conflict: not under 24 m), 8.3 m at update 22:
  // the evaluator counts that update's pair as a conflict and as a collision. Each plane's
  // bearing to its waypoint, recomputed every update, holds it within centimetres of its
  // meridian, so the haversine is the along-line gap's.
  ASSERT_EQ(m.crashes, 1);
  EXPECT_DOUBLE_EQ(m.crash_events[0].time_s, 22.0);
  EXPECT_NEAR(m.crash_events[0].distance_m, (500.0 - 22 * 22.352) * kNorthSouth, 1e-3);
  EXPECT_EQ(m.crashed_uavs, 2);
  EXPECT_EQ(m.conflicts, 1);
  const ScoreSheet s = score_sheet(m);
  EXPECT_EQ(s.waypoints_achieved, 0);
  EXPECT_EQ(s.collisions, 1);
  EXPECT_EQ(s.score, -1);
  ASSERT_TRUE(s.planes[0].time_of_death_s);
  EXPECT_DOUBLE_EQ(*s.planes[0].time_of_death_s, 22.0);
  // Every update's haversine length is 11.176 m exactly (the test bed's longitude step makes it).
  EXPECT_NEAR(s.planes[0].distance_travelled_m, 22 * 11.176, 1e-6);
}

// The evaluator counts the waypoints reached before it checks the pairs: a plane that reaches
// its last waypoint in the update it collides in still scores it.
TEST(AuburnPreset, ALastWaypointReachedInTheCollidingUpdateCounts) {
  const Preset preset = preset_by_name("auburn");
  Scenario s = head_on(0.0, preset);
  // a is at y = 100 + 11.176 k: 11.9 m short of this point at update 22 (inside the 12 m
  // radius), 23.1 m at update 21; the pair collides at update 22, 8.3 m apart.
  s.uavs[0].waypoints = {{500, 100 + 22 * 11.176 + 11.9}};
  const RunMetrics m = run(s, "none", preset).metrics;
  ASSERT_EQ(m.crashes, 1);
  EXPECT_DOUBLE_EQ(m.crash_events[0].time_s, 22.0);
  EXPECT_EQ(m.conflicts, 1);
  const ScoreSheet sheet = score_sheet(m);
  EXPECT_EQ(sheet.waypoints_achieved, 1);
  EXPECT_EQ(sheet.score, 5 - 1);
}

TEST(AuburnPreset, PassAt20mIsOneConflictAndScoresNine) {
  const Preset preset = preset_by_name("auburn");
  const RunMetrics m = run(head_on(20.0, preset), "none", preset).metrics;
  // Under 24 m only at update 22: sqrt(20^2 + 8.256^2) = 21.6 m; at 21 and 23 the along-line
  // gap (30.6 m, 14.1 m) is already over sqrt(24^2 - 20^2) = 13.3 m.
  EXPECT_EQ(m.crashes, 0);
  EXPECT_EQ(m.conflicts, 1);
  // The planes zig-zag about their meridians by up to 0.11 m an update (the test bed's
  // latitude step is short of 11.176 m on its sphere, and the rest goes east or west).
  EXPECT_NEAR(m.min_separation_m, std::hypot(20.0, (500.0 - 22 * 22.352) * kNorthSouth), 0.05);
  // Within 12 m of their waypoints at updates 44 (500 - 44 x 11.176 = 8.3 m) and 71 (6.5 m).
  ASSERT_EQ(m.uavs.size(), 2u);
  EXPECT_DOUBLE_EQ(*m.uavs[1].completion_time_s, 44.0);
  EXPECT_DOUBLE_EQ(*m.uavs[0].completion_time_s, 71.0);
  const ScoreSheet s = score_sheet(m);
  EXPECT_EQ(s.waypoints_achieved, 2);
  EXPECT_EQ(s.score, 5 * 2 - 1);
}

TEST(AuburnPreset, TurnsAtMost22Point5DegreesAnUpdateThenFliesStraight) {
  const Preset preset = preset_by_name("auburn");
  // Starting north, a waypoint due east: 22.5, 45, 67.5, 90 degrees after four updates (the
  // bearing to a point 800 m east is 90 within 0.01 degree), each update 11.176 m on the
  // sphere, flown from the test bed's corner (no course: its own).
  UavMission a = uav("a", {100, 500}, {{900, 500}}, preset.world.speed_mps);
  a.spec.max_turn_rate_rad_s = deg_to_rad(preset.world.max_turn_rate_dps);
  const Scenario s = scenario({a}, 1000.0);
  const RunOutput out = run(s, "none", preset, true);
  const auto& samples = out.trace->samples[0];
  ASSERT_GE(samples.size(), 5u);
  const TestbedGeometry earth(kTestbedNorthWest, 1000.0);
  for (int k = 1; k <= 4; ++k) {
    const std::size_t i = std::size_t(k);
    EXPECT_NEAR(samples[i].heading_rad, deg_to_rad(22.5 * k), 1e-9) << k;
    EXPECT_NEAR(earth.distance_m(samples[i - 1].position_m, samples[i].position_m), 11.176, 1e-6)
        << k;
    // Along the heading in the local metres, to within the step's short latitude.
    const Vec2 step = samples[i].position_m - samples[i - 1].position_m;
    EXPECT_NEAR(step.y, 11.176 * std::cos(deg_to_rad(22.5 * k)), 1e-6) << k;
  }
}

}  // namespace
}  // namespace uavca
