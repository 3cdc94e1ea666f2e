// What the autopilot counts as a waypoint reached, flown tick by tick: a waypoint inside the
// turn circle is still reached (the pass bound does not bring back orbiting), a waypoint passed
// far to the side is not, and never two in one tick. The distances are measured here, from the
// poses flown.
#include "sim/autopilot.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angle.hpp"
#include "sim/sim_params.hpp"
#include "support/thesis_field.hpp"

namespace uavca {
namespace {

using testing_support::kThesisField;

UavMission mission_from(Vec2 start, double heading_rad, std::vector<Vec2> waypoints) {
  UavMission m;
  m.id = "own";
  m.start = start;
  m.heading_rad = heading_rad;
  m.waypoints = std::move(waypoints);
  return m;
}

Autopilot at_start(const UavMission& m) {
  Autopilot a;
  a.pose = {m.start, m.initial_heading_rad()};
  a.leg_from = m.start;
  return a;
}

// Flies until the next waypoint counts; the tick it counted at and the measured distance then.
struct Reach {
  int tick = -1;
  double miss_m = 0.0;
  double recorded_miss_m = 0.0;
};
Reach fly_to_next(Autopilot& a, const UavMission& m, const SimParams& sim, int max_ticks) {
  for (int k = 1; k <= max_ticks; ++k) {
    a.pose = a.fly(kThesisField, m, sim).pose;
    const Vec2 w = m.waypoints[a.next_waypoint];
    if (const auto miss = a.advance(kThesisField, m, sim))
      return {k, distance(a.pose.position, w), *miss};
  }
  return {};
}

TEST(Autopilot, AWaypointInsideTheTurnCircleIsStillReached) {
  // East-bound at (250, 250): the right turn circle's centre is 13 m south. Waypoints inside
  // either circle and outside the acceptance radius, which a UAV aiming at them orbits.
  const SimParams sim;
  const double r = UavSpec{}.turn_radius_m();
  int cases = 0;
  for (const double side : {-1.0, 1.0}) {
    for (const double ahead : {-6.0, -2.0, 0.0, 3.0, 6.0}) {
      for (const double offset : {10.5, 14.0, 18.0, 22.0}) {
        const Vec2 centre{250.0, 250.0 + side * r};
        const Vec2 w{250.0 + ahead, 250.0 + side * offset};
        if (distance(w, centre) >= r || distance(w, {250.0, 250.0}) <= sim.acceptance_radius_m) {
          continue;
        }
        ++cases;
        const UavMission m = mission_from({250.0, 250.0}, 0.5 * kPi, {w});
        Autopilot a = at_start(m);
        const Reach reach = fly_to_next(a, m, sim, 1200);
        ASSERT_GE(reach.tick, 0) << "orbits (" << w.x << ", " << w.y << ")";
        EXPECT_LE(reach.miss_m, r + 1e-9) << w.x << ", " << w.y;
        EXPECT_NEAR(reach.recorded_miss_m, reach.miss_m, 1e-12);
      }
    }
  }
  EXPECT_GE(cases, 12);
}

TEST(Autopilot, AWaypointPassedFarToTheSideIsNotReached) {
  // A plan leads the UAV north along x = 250, 30 m east of the waypoint at (220, 300): it
  // crosses the waypoint's line 30 m from it. Before the bound that counted.
  const SimParams sim;
  const UavMission m = mission_from({250.0, 200.0}, 0.0, {{220.0, 300.0}, {220.0, 450.0}});
  Autopilot a = at_start(m);
  a.leg_from = {220.0, 200.0};  // the leg runs north, so its line through the waypoint is y = 300
  a.pursuit = PathPursuit({{250.0, 200.0}, {250.0, 350.0}});
  for (int k = 0; k < 280; ++k) {  // 140 m: 50 m past the line
    a.pose = a.fly(kThesisField, m, sim).pose;
    ASSERT_FALSE(a.advance(kThesisField, m, sim))
        << "counted at " << a.pose.position.x << ", " << a.pose.position.y << ", "
        << distance(a.pose.position, m.waypoints[0]) << " m away";
  }
  EXPECT_EQ(a.next_waypoint, 0u);
}

TEST(Autopilot, NeverTwoWaypointsInOneTick) {
  // Three waypoints on one point: they count on three successive ticks.
  const SimParams sim;
  const Vec2 w{260.0, 250.0};
  const UavMission m = mission_from({250.0, 250.0}, 0.5 * kPi, {w, w, w, {400.0, 250.0}});
  Autopilot a = at_start(m);
  const Reach first = fly_to_next(a, m, sim, 100);
  ASSERT_GE(first.tick, 0);
  EXPECT_EQ(a.next_waypoint, 1u);
  EXPECT_EQ(fly_to_next(a, m, sim, 1).tick, 1);
  EXPECT_EQ(a.next_waypoint, 2u);
  EXPECT_EQ(fly_to_next(a, m, sim, 1).tick, 1);
  EXPECT_EQ(a.next_waypoint, 3u);
}

TEST(Autopilot, RadiusOnlyReachIgnoresTheLine) {
  SimParams sim;
  sim.radius_only_reach = true;
  const UavMission m = mission_from({250.0, 200.0}, 0.0, {{238.0, 300.0}, {238.0, 450.0}});
  Autopilot a = at_start(m);
  a.leg_from = {238.0, 200.0};
  a.pursuit = PathPursuit({{250.0, 200.0}, {250.0, 350.0}});  // 12 m east: within the bound
  for (int k = 0; k < 280; ++k) {
    a.pose = a.fly(kThesisField, m, sim).pose;
    ASSERT_FALSE(a.advance(kThesisField, m, sim));
  }
  sim.radius_only_reach = false;
  Autopilot b = at_start(m);
  b.leg_from = {238.0, 200.0};
  b.pursuit = PathPursuit({{250.0, 200.0}, {250.0, 350.0}});
  EXPECT_GE(fly_to_next(b, m, sim, 280).tick, 0);
}

}  // namespace
}  // namespace uavca
